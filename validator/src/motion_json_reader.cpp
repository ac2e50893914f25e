// JSON motion reader (schema in motion_io.h) on nlohmann's SAX interface: numbers go straight into the
// Motion, so memory is the motion itself (a DOM took ~21× the file's size: a 64 MB file peaked at 1.4 GB).
#include <set>

#include <nlohmann/json.hpp>

#include "han/validator/motion_io.h"

namespace han::validator {
namespace {

using nlohmann::json;

Error type_error(const std::string& field, const char* what) {
  return make_error("motion_parse_error", std::string("expected ") + what, field);
}

// Where a value is going: the open containers from the document down.
enum class Ctx { top, frames, frame, root_pos, root_quat, joints, contacts, joint_names, skip_array, skip_object };

struct Level {
  explicit Level(Ctx c) : ctx(c) {}
  Ctx ctx;
  std::size_t count = 0;       // elements seen (arrays)
  std::set<std::string> keys;  // keys seen (objects): a repeated key is an error
  std::string key;             // the current key (objects)
};

// More frames than max_duration_s at max_fps can never pass validation: stop reading there.
std::size_t frame_bound(const MotionLimits& l) {
  const double n = l.max_duration_s * l.max_fps + 1;
  return n >= 0 && n < 1e9 ? static_cast<std::size_t>(n) : std::size_t(1e9);
}

class MotionSax {
 public:
  explicit MotionSax(const MotionLimits& limits)
      : limits_(limits), max_frames_(frame_bound(limits)) {}

  bool null() { return scalar(Scalar::null, 0); }
  bool boolean(bool v) { return scalar(Scalar::boolean, v ? 1 : 0); }
  bool number_integer(json::number_integer_t v) { return scalar(Scalar::number, static_cast<double>(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return scalar(Scalar::number, static_cast<double>(v)); }
  bool number_float(json::number_float_t v, const json::string_t&) { return scalar(Scalar::number, v); }
  bool string(json::string_t& v) {
    if (!stack_.empty() && stack_.back().ctx == Ctx::joint_names) {
      names_.push_back(std::move(v));
      ++stack_.back().count;
      return true;
    }
    return scalar(Scalar::string, 0);
  }
  bool binary(json::binary_t&) { return fail(type_error("", "JSON text")); }
  bool start_object(std::size_t) { return open(true); }
  bool start_array(std::size_t) { return open(false); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(json::string_t& k) {
    Level& l = stack_.back();
    if (!l.keys.insert(k).second) return fail(make_error("motion_duplicate_key", "the same key twice", child_field(k)));
    l.key = std::move(k);
    return true;
  }

  // Never nlohmann's message: it quotes the input.
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
    if (ex.id == 406)  // a number beyond a double (1e999): JSON has no inf, so this is the non-finite case
      return fail(make_error("motion_non_finite", "number out of range", element_field()));
    return fail(make_error("motion_parse_error", "malformed JSON", "byte " + std::to_string(position)));
  }

  Result<Motion> take() && {
    if (error_) return *error_;
    if (!fps_) return type_error("fps", "a number");
    if (!saw_frames_) return type_error("frames", "an array");
    auto v = validate_motion(std::move(motion_), limits_);
    if (!v) return v;
    if (auto s = check_joint_names(static_cast<std::size_t>(v->joint_count)); !s) return s.error();
    return v;
  }

 private:
  enum class Scalar { null, boolean, number, string };

  std::string frame_field() const { return "frames[" + std::to_string(motion_.frames.size() - 1) + "]"; }
  std::string child_field(const std::string& key) const {
    for (auto it = stack_.rbegin(); it != stack_.rend(); ++it)
      if (it->ctx == Ctx::frame) return frame_field() + "." + key;
    return key;
  }
  std::string array_field() const {
    switch (stack_.back().ctx) {
      case Ctx::root_pos: return frame_field() + ".root_pos";
      case Ctx::root_quat: return frame_field() + ".root_quat_wxyz";
      case Ctx::joints: return frame_field() + ".joints";
      case Ctx::contacts: return frame_field() + ".contacts";
      case Ctx::joint_names: return "joint_names";
      case Ctx::frames: return "frames";
      default: return "";
    }
  }
  // The place of the value being read now.
  std::string element_field() const {
    if (stack_.empty()) return "";
    const Level& l = stack_.back();
    if (l.ctx == Ctx::top || l.ctx == Ctx::frame) return child_field(l.key);
    const std::string a = array_field();
    return a.empty() ? "" : a + "[" + std::to_string(l.count) + "]";
  }

  bool fail(Error e) {
    if (!error_) error_ = std::move(e);
    return false;
  }
  Ctx refuse(Error e, Ctx c) {
    fail(std::move(e));
    return c;
  }
  // A wrong element inside a fixed-size array: reported after the length, as a whole-array check would.
  void defer(Error e) {
    if (!deferred_) deferred_ = std::move(e);
  }

  bool scalar(Scalar kind, double v) {
    if (stack_.empty()) return fail(type_error("", "a JSON object"));
    Level& l = stack_.back();
    switch (l.ctx) {
      case Ctx::top: return top_scalar(kind, v);
      case Ctx::frames: return fail(type_error(element_field(), "an object"));
      case Ctx::frame:
        if (l.key == "contacts" && kind == Scalar::null) return true;
        if (l.key == "root_pos" || l.key == "root_quat_wxyz" || l.key == "joints" || l.key == "contacts")
          return fail(type_error(child_field(l.key), "an array"));
        return true;
      case Ctx::root_pos:
      case Ctx::root_quat:
      case Ctx::joints:
      case Ctx::contacts: return number(kind, v);
      case Ctx::joint_names: return fail(type_error(element_field(), "a string"));
      case Ctx::skip_array:
      case Ctx::skip_object: return true;
    }
    return true;
  }

  bool top_scalar(Scalar kind, double v) {
    const std::string& key = stack_.back().key;
    if (key == "fps") {
      if (kind != Scalar::number) return fail(type_error("fps", "a number"));
      motion_.fps = v;
      fps_ = true;
    } else if (key == "frames") {
      return fail(type_error("frames", "an array"));
    } else if (key == "joint_names") {
      return fail(type_error("joint_names", "an array"));
    }
    return true;
  }

  // Called for every number of the file: the field name is built only for an error.
  bool number(Scalar kind, double v) {
    Level& l = stack_.back();
    MotionFrame& f = motion_.frames.back();
    if (l.ctx == Ctx::contacts) return contact_flag(kind, v, f);
    if (kind != Scalar::number) {
      Error e = type_error(element_field(), "a number");
      ++l.count;
      if (l.ctx == Ctx::joints) return fail(std::move(e));
      defer(std::move(e));
      return true;
    }
    const std::size_t k = l.count++;
    if (l.ctx == Ctx::root_pos && k < 3) f.root_pos[k] = v;
    if (l.ctx == Ctx::root_quat && k < 4) f.root_quat_wxyz[k] = v;
    if (l.ctx == Ctx::joints) {
      if (limits_.expected_joints > 0 && k >= static_cast<std::size_t>(limits_.expected_joints))
        return fail(make_error("motion_joint_count",
                               "frame has more than " + std::to_string(limits_.expected_joints) + " joints",
                               array_field()));
      f.joints.push_back(v);
    }
    return true;
  }

  bool contact_flag(Scalar kind, double v, MotionFrame& f) {
    const bool ok = kind == Scalar::boolean || (kind == Scalar::number && (v == 0.0 || v == 1.0));
    if (!ok) defer(make_error("motion_bad_contact_flag", "a contact flag must be 0 or 1", element_field()));
    const std::size_t k = stack_.back().count++;
    if (ok && k < 4) (*f.contacts)[k] = v == 1.0 ? 1 : 0;
    return true;
  }

  bool open(bool object) {
    if (stack_.empty()) {
      if (!object) return fail(type_error("", "a JSON object"));
      stack_.emplace_back(Ctx::top);
      return true;
    }
    const Ctx next = child_of(stack_.back(), object);
    if (error_) return false;
    if (next == Ctx::skip_array || next == Ctx::skip_object) {
      if (stack_.size() >= kMaxSkipDepth) return fail(make_error("motion_parse_error", "nested too deep", ""));
    }
    stack_.emplace_back(next);
    return true;
  }

  // What a container opened inside `parent` holds; sets error_ for one in the wrong place.
  Ctx child_of(Level& parent, bool object) {
    const Ctx skip = object ? Ctx::skip_object : Ctx::skip_array;
    switch (parent.ctx) {
      case Ctx::top: return top_child(parent.key, object);
      case Ctx::frames:
        if (!object) return refuse(type_error(element_field(), "an object"), skip);
        ++parent.count;
        if (motion_.frames.size() >= max_frames_)
          return refuse(make_error("motion_too_long", "more frames than the longest motion allowed", "frames"), skip);
        motion_.frames.emplace_back();
        if (limits_.expected_joints > 0) motion_.frames.back().joints.reserve(limits_.expected_joints);
        return Ctx::frame;
      case Ctx::frame: return frame_child(parent.key, object);
      case Ctx::root_pos:
      case Ctx::root_quat:
      case Ctx::contacts: {
        const std::string at = element_field();
        ++parent.count;
        defer(parent.ctx == Ctx::contacts ? make_error("motion_bad_contact_flag", "a contact flag must be 0 or 1", at)
                                          : type_error(at, "a number"));
        return skip;
      }
      case Ctx::joints: return refuse(type_error(element_field(), "a number"), skip);
      case Ctx::joint_names: return refuse(type_error(element_field(), "a string"), skip);
      case Ctx::skip_array:
      case Ctx::skip_object: return skip;
    }
    return skip;
  }

  Ctx top_child(const std::string& key, bool object) {
    const Ctx skip = object ? Ctx::skip_object : Ctx::skip_array;
    if (key == "fps") return refuse(type_error("fps", "a number"), skip);
    if (key == "frames") {
      if (object) return refuse(type_error("frames", "an array"), skip);
      saw_frames_ = true;
      return Ctx::frames;
    }
    if (key == "joint_names") {
      if (object) return refuse(type_error("joint_names", "an array"), skip);
      has_names_ = true;
      return Ctx::joint_names;
    }
    return skip;
  }

  Ctx frame_child(const std::string& key, bool object) {
    const Ctx skip = object ? Ctx::skip_object : Ctx::skip_array;
    Ctx c = skip;
    if (key == "root_pos") c = Ctx::root_pos;
    if (key == "root_quat_wxyz") c = Ctx::root_quat;
    if (key == "joints") c = Ctx::joints;
    if (key == "contacts") c = Ctx::contacts;
    if (c == skip) return skip;
    if (object) return refuse(type_error(child_field(key), "an array"), skip);
    if (c == Ctx::contacts) motion_.frames.back().contacts.emplace();
    return c;
  }

  bool close() {
    const Level l = std::move(stack_.back());
    stack_.pop_back();
    switch (l.ctx) {
      case Ctx::root_pos: return fixed_done(l, 3, ".root_pos");
      case Ctx::root_quat: return fixed_done(l, 4, ".root_quat_wxyz");
      case Ctx::contacts: return contacts_done(l);
      case Ctx::frame: return frame_done(l);
      default: return true;
    }
  }

  bool fixed_done(const Level& l, std::size_t n, const char* part) {
    if (l.count != n)
      return fail(make_error("motion_column_count",
                             "expected " + std::to_string(n) + " numbers, got " + std::to_string(l.count),
                             frame_field() + part));
    if (deferred_) return fail(*std::exchange(deferred_, std::nullopt));
    return true;
  }

  bool contacts_done(const Level& l) {
    if (l.count != 4)
      return fail(make_error("motion_column_count", "expected 4 contact flags", frame_field() + ".contacts"));
    if (deferred_) return fail(*std::exchange(deferred_, std::nullopt));
    return true;
  }

  bool frame_done(const Level& l) {
    for (const char* key : {"root_pos", "root_quat_wxyz", "joints"})
      if (!l.keys.count(key)) return fail(make_error("motion_parse_error", "missing field", frame_field() + "." + key));
    return true;
  }

  Status check_joint_names(std::size_t joints) const {
    if (!has_names_) return ok_status();
    if (names_.size() != joints)
      return make_error("motion_joint_count", "joint_names has " + std::to_string(names_.size()) + " names",
                        "joint_names");
    for (std::size_t k = 0; k < names_.size(); ++k)
      if (!limits_.joint_names.empty() && (k >= limits_.joint_names.size() || names_[k] != limits_.joint_names[k]))
        return make_error("motion_joint_names", "joint name differs from the robot's joint order",
                          "joint_names[" + std::to_string(k) + "]");
    return ok_status();
  }

  static constexpr std::size_t kMaxSkipDepth = 64;  // unknown keys may hold JSON, but not without bound

  const MotionLimits& limits_;
  const std::size_t max_frames_;
  Motion motion_;
  std::vector<Level> stack_;
  std::vector<std::string> names_;
  std::optional<Error> error_, deferred_;
  bool fps_ = false, saw_frames_ = false, has_names_ = false;
};

}  // namespace

Result<Motion> parse_motion_json(std::string_view text, const MotionLimits& limits) {
  if (text.size() > limits.max_bytes) return make_error("motion_too_large", "motion above the size limit");
  MotionSax sax(limits);
  json::sax_parse(text.begin(), text.end(), &sax, nlohmann::detail::input_format_t::json, true, false);
  return std::move(sax).take();
}

}  // namespace han::validator
