#include "han/eip712/json_strict.h"

#include <string>
#include <vector>

namespace han::eip712 {
namespace {

using nlohmann::json;

// nlohmann's SAX interface, building the document itself so that it can refuse what json::parse accepts.
class StrictBuilder {
 public:
  explicit StrictBuilder(const JsonLimits& limits) : limits_(limits) {}

  bool null() { return put(nullptr); }
  bool boolean(bool v) { return put(v); }
  bool number_integer(json::number_integer_t v) { return put(v); }
  bool number_unsigned(json::number_unsigned_t v) { return put(v); }
  bool number_float(json::number_float_t v, const json::string_t&) { return put(v); }
  bool string(json::string_t& v) { return put(std::move(v)); }
  bool binary(json::binary_t&) { return fail("invalid_json", "binary values are not JSON", ""); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(json::string_t& k) {
    json& object = *stack_.back();
    if (object.contains(k)) return fail("json_duplicate_key", "an object has the same key twice", path(k));
    slot_ = &object[k];
    keys_.back() = std::move(k);
    return true;
  }

  // Only the position: nlohmann's own message quotes the bytes it read.
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
    const bool overflow = ex.id == 406;  // out_of_range: a number beyond a double (1e999)
    return fail("invalid_json", overflow ? "number beyond the range of a double" : "malformed JSON",
                "byte " + std::to_string(position));
  }

  Result<json> take() && {
    if (error_) return *error_;
    return std::move(root_);
  }

 private:
  template <typename V>
  json* place(V&& v) {
    if (stack_.empty()) {
      root_ = json(std::forward<V>(v));
      return &root_;
    }
    json& top = *stack_.back();
    if (top.is_array()) {
      top.push_back(json(std::forward<V>(v)));
      return &top.back();
    }
    *slot_ = json(std::forward<V>(v));
    return slot_;
  }

  template <typename V>
  bool put(V&& v) {
    if (++values_ > limits_.max_values)
      return fail("json_too_many_values", "more than " + std::to_string(limits_.max_values) + " values", "");
    place(std::forward<V>(v));
    return true;
  }

  bool open(json container) {
    if (stack_.size() >= limits_.max_depth)
      return fail("json_too_deep", "nested deeper than " + std::to_string(limits_.max_depth), "");
    if (++values_ > limits_.max_values)
      return fail("json_too_many_values", "more than " + std::to_string(limits_.max_values) + " values", "");
    stack_.push_back(place(std::move(container)));
    keys_.emplace_back();
    return true;
  }

  bool close() {
    stack_.pop_back();
    keys_.pop_back();
    return true;
  }

  // "a.b[3].k": only built for an error.
  std::string path(const std::string& last) const {
    std::string out;
    for (std::size_t i = 0; i + 1 < stack_.size(); ++i) {
      if (stack_[i]->is_array()) {
        out += "[" + std::to_string(stack_[i]->size() - 1) + "]";
      } else {
        out += (out.empty() ? "" : ".") + keys_[i];
      }
    }
    return out + (out.empty() ? "" : ".") + last;
  }

  bool fail(std::string code, std::string detail, std::string field) {
    if (!error_) error_ = make_error(std::move(code), std::move(detail), std::move(field));
    return false;
  }

  const JsonLimits& limits_;
  json root_;
  std::vector<json*> stack_;
  std::vector<std::string> keys_;  // the current key of each open object
  json* slot_ = nullptr;           // where the next value of the innermost object goes
  std::size_t values_ = 0;
  std::optional<Error> error_;
};

}  // namespace

Result<json> parse_json_strict(std::string_view text, const JsonLimits& limits) {
  if (text.size() > limits.max_bytes)
    return make_error("json_too_large", "input above " + std::to_string(limits.max_bytes) + " bytes");
  StrictBuilder builder(limits);
  json::sax_parse(text.begin(), text.end(), &builder, nlohmann::detail::input_format_t::json, true, false);
  return std::move(builder).take();
}

json parse_peer_json(std::string_view text) {
  JsonLimits limits;
  limits.max_bytes = text.size();
  limits.max_values = text.size();  // a value takes at least a byte: the size is the bound
  auto j = parse_json_strict(text, limits);
  return j ? std::move(*j) : json(json::value_t::discarded);
}

}  // namespace han::eip712
