// One error channel for the libraries: a value or an Error with a stable code and the field it concerns.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace han {

/// A failure the caller can map to an HTTP status or an exit code. `code` is stable (tests assert on it),
/// `field` names the offending input path (e.g. `message.physics.trackedMs`), `detail` is for humans.
struct Error {
  std::string code;
  std::string detail;
  std::string field;
};

/// Thrown only by Result::value() on misuse; libraries never throw for bad input.
class BadResultAccess : public std::logic_error {
 public:
  explicit BadResultAccess(const Error& e) : std::logic_error(e.code + ": " + e.detail), error(e) {}
  Error error;
};

/// A value of type T or an Error (std::expected is C++23; this is the subset we need).
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}          // NOLINT(google-explicit-constructor)
  Result(Error error) : v_(std::move(error)) {}      // NOLINT(google-explicit-constructor)

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  const T& value() const& { check(); return std::get<0>(v_); }
  T& value() & { check(); return std::get<0>(v_); }
  // On a temporary Result the value is moved out, not referenced: `for (auto& x : f().value())` and
  // `const auto& v = *f();` would otherwise hold a reference into a Result destroyed at the end of the
  // full expression (stack-use-after-scope; ASan found one in a registry test).
  T value() && { check(); return std::get<0>(std::move(v_)); }
  T value() const&& = delete;
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  T operator*() && { return std::move(*this).value(); }
  T operator*() const&& = delete;
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  const Error& error() const& { return std::get<1>(v_); }
  Error error() && { return std::get<1>(std::move(v_)); }

 private:
  void check() const {
    if (!ok()) throw BadResultAccess(std::get<1>(v_));
  }
  std::variant<T, Error> v_;
};

/// Result of an operation that yields nothing but may fail.
struct Unit {};
using Status = Result<Unit>;
inline Status ok_status() { return Unit{}; }

inline Error make_error(std::string code, std::string detail, std::string field = {}) {
  return Error{std::move(code), std::move(detail), std::move(field)};
}

}  // namespace han
