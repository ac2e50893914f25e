// Reading config objects field by field: every field optional, range-checked, unknown keys refused,
// and the first problem reported as `config_invalid` with the field's path.
#pragma once

#include <optional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "han/eip712/result.h"

namespace han::validator {

class JsonFields {
 public:
  JsonFields(const nlohmann::json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) fail(path_, "must be an object");
  }

  void number(const char* key, double& out, double lo, double hi) {
    seen_.insert(key);
    if (err_ || !j_.is_object() || !j_.contains(key)) return;
    const auto& v = j_.at(key);
    if (!v.is_number()) return fail(path_ + "." + key, "must be a number");
    const double x = v.get<double>();
    if (!(x >= lo && x <= hi)) return fail(path_ + "." + key, "out of range");
    out = x;
  }

  void integer(const char* key, int& out, int lo, int hi) {
    double x = out;
    number(key, x, lo, hi);
    if (err_) return;
    if (x != static_cast<double>(static_cast<int>(x))) return fail(path_ + "." + key, "must be an integer");
    out = static_cast<int>(x);
  }

  void text(const char* key, std::string& out) {
    seen_.insert(key);
    if (err_ || !j_.is_object() || !j_.contains(key)) return;
    const auto& v = j_.at(key);
    if (!v.is_string()) return fail(path_ + "." + key, "must be a string");
    out = v.get<std::string>();
  }

  /// Marks a key handled elsewhere.
  void skip(const char* key) { seen_.insert(key); }

  std::optional<Error> finish() {
    if (!err_ && j_.is_object()) {
      for (const auto& [k, v] : j_.items()) {
        if (seen_.count(k) == 0) fail(path_ + "." + k, "unknown field");
      }
    }
    return err_;
  }

 private:
  void fail(const std::string& field, const std::string& why) {
    if (!err_) err_ = make_error("config_invalid", field + " " + why, field);
  }
  const nlohmann::json& j_;
  std::string path_;
  std::set<std::string> seen_;
  std::optional<Error> err_;
};

}  // namespace han::validator
