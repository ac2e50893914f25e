#include "episode_request.h"

#include <cmath>
#include <set>

#include "han/gateway/request_fields.h"

namespace han::gateway {

namespace {

using nlohmann::json;

Error missing(const std::string& field) { return make_error("missing_field", field + " is required", field); }
Error invalid(const std::string& field, const std::string& why) {
  return make_error("invalid_field", field + " " + why, field);
}

const std::set<std::string>& known_keys() {
  static const std::set<std::string> kKeys = {
      "robot", "task",       "contributor", "capturedAt", "motion", "motionCsv",       "fps",
      "episodeHash", "submissionSignature", "scores", "diversity", "embedding", "physics", "source",
      "embodiment", "scene", "taskDescription"};
  return kKeys;
}

Result<double> unit_number(const json& v, const std::string& field) {
  if (!v.is_number()) return invalid(field, "must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < 0 || x > 1) return invalid(field, "must be in [0, 1]");
  return x;
}

Result<std::map<std::string, double>> scores(const json& body, const QualityConfig& q) {
  auto it = body.find("scores");
  if (it == body.end()) return missing("scores");
  if (!it->is_object()) return invalid("scores", "must be an object of score name → number");
  std::map<std::string, double> out;
  for (const auto& [name, v] : it->items()) {
    if (!q.score_weights.count(name)) return make_error("unknown_field", "scores." + name + " is not a configured score", "scores." + name);
    auto x = unit_number(v, "scores." + name);
    if (!x) return x.error();
    out[name] = *x;
  }
  for (const auto& [name, w] : q.score_weights) {
    if (!out.count(name)) return missing("scores." + name);
  }
  return out;
}

Result<std::vector<float>> embedding(const json& body, std::size_t max_dim) {
  auto it = body.find("embedding");
  if (it == body.end() || it->is_null()) return std::vector<float>();
  if (!it->is_array() || it->empty()) return invalid("embedding", "must be a non-empty array of numbers");
  if (it->size() > max_dim) return invalid("embedding", "has more than " + std::to_string(max_dim) + " values");
  std::vector<float> out;
  out.reserve(it->size());
  for (std::size_t i = 0; i < it->size(); ++i) {
    const json& v = (*it)[i];
    const std::string field = "embedding[" + std::to_string(i) + "]";
    if (!v.is_number()) return invalid(field, "must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || std::fabs(x) > 1e30) return invalid(field, "must be finite and |x| ≤ 1e30");
    out.push_back(static_cast<float>(x));
  }
  return out;
}

Result<std::uint64_t> captured_at(const json& body) {
  auto it = body.find("capturedAt");
  if (it == body.end()) return missing("capturedAt");
  if (!it->is_number_unsigned() || it->get<std::uint64_t>() > (std::uint64_t{1} << 53)) {
    return invalid("capturedAt", "must be Unix seconds (a non-negative integer)");
  }
  return it->get<std::uint64_t>();
}

// SPEC §4.1: a CSV motion is 30 fps unless told (as `hanctl validate` and `hash-motion` read one).
constexpr double kCsvDefaultFps = 30;

// The motion: `motion` (SPEC §4.1 JSON object) or `motionCsv` (+ `fps`), exactly one of them.
Result<validator::Motion> motion(const json& body, const RequestLimits& l) {
  validator::MotionLimits ml;
  ml.expected_joints = static_cast<int>(l.joint_names.size());
  ml.joint_names = l.joint_names;
  ml.max_duration_s = l.config->episodes.max_duration_s;
  ml.max_bytes = l.config->server.max_body_bytes;
  const bool has_json = body.contains("motion"), has_csv = body.contains("motionCsv");
  if (has_json == has_csv) return make_error(has_json ? "invalid_field" : "missing_field",
                                              "give exactly one of motion and motionCsv", "motion");
  Result<validator::Motion> m = make_error("unreachable", "");
  if (has_json) {
    if (!body["motion"].is_object()) return invalid("motion", "must be a motion object (SPEC §4.1)");
    if (body.contains("fps")) return invalid("fps", "goes inside motion for a JSON motion");
    m = validator::parse_motion_json(body["motion"].dump(), ml);
  } else {
    if (!body["motionCsv"].is_string()) return invalid("motionCsv", "must be a string");
    // A given fps is checked (a number here, then in [10, 240] by the reader); only an absent one is 30.
    auto fps = body.find("fps");
    if (fps != body.end() && (!fps->is_number() || !std::isfinite(fps->get<double>()))) {
      return invalid("fps", "must be a number");
    }
    const double rate = fps == body.end() ? kCsvDefaultFps : fps->get<double>();
    m = validator::parse_motion_csv(body["motionCsv"].get_ref<const std::string&>(), rate, ml);
  }
  if (!m) {
    const Error& e = m.error();
    const std::string base = has_json ? "motion" : "motionCsv";
    const std::string field = e.field == "fps" ? (has_json ? "motion.fps" : "fps")
                              : e.field.empty() ? base : base + "." + e.field;
    // An episode over the limit is not wrong, only long: say how to submit it (docs/validator.md).
    const std::string hint = e.code == "motion_too_long"
                                 ? "; cut it into segments (hanctl segment FILE --out DIR) and submit each"
                                 : "";
    return make_error(e.code, e.detail + hint, field);
  }
  return m;
}

template <typename T>
Status take(Result<T> r, T& out) {
  if (!r) return r.error();
  out = std::move(*r);
  return ok_status();
}

Status identity(const json& body, const RequestLimits& l, EpisodeRequest& r) {
  if (auto s = take(text_field(body, "robot", true), r.robot); !s) return s;
  if (r.robot != l.config->robot) return make_error("unknown_robot", "this gateway validates " + l.config->robot, "robot");
  if (auto s = take(text_field(body, "task", true), r.task); !s) return s;
  std::string contributor;
  if (auto s = take(text_field(body, "contributor", true), contributor); !s) return s;
  auto addr = Address::parse(contributor);
  if (!addr) return invalid("contributor", "is not an address: " + addr.error().detail);
  if (addr->is_zero()) return invalid("contributor", "must not be the zero address");
  r.contributor = *addr;
  if (auto s = take(captured_at(body), r.captured_at); !s) return s;
  std::string sig;
  if (auto s = take(text_field(body, "submissionSignature", true), sig); !s) return s;
  auto parsed = Signature::from_hex(sig);
  if (!parsed) return invalid("submissionSignature", "must be 0x + 65 bytes of hex");
  r.submission_signature = *parsed;
  std::string hash;
  if (auto s = take(text_field(body, "episodeHash", false), hash); !s) return s;
  if (!hash.empty()) {
    auto h = Bytes32::from_hex(hash);
    if (!h) return invalid("episodeHash", "must be 0x + 32 bytes of hex");
    r.claimed_hash = *h;
  }
  return ok_status();
}

Status metadata(const json& body, EpisodeRequest& r) {
  const std::pair<const char*, std::string*> fields[] = {
      {"source", &r.source}, {"embodiment", &r.embodiment}, {"scene", &r.scene}, {"taskDescription", &r.task_description}};
  for (const auto& [key, out] : fields) {
    if (auto s = take(text_field(body, key, false), *out); !s) return s;
  }
  auto physics = body.find("physics");
  if (physics != body.end() && !physics->is_null()) {
    if (!physics->is_object()) return invalid("physics", "must be an object");
    r.physics = *physics;
  }
  return ok_status();
}

}  // namespace

Result<EpisodeRequest> parse_episode_request(const json& body, const RequestLimits& l) {
  if (!body.is_object()) return invalid("", "the request body must be a JSON object");
  if (auto s = only_known_fields(body, known_keys()); !s) return s.error();
  EpisodeRequest r;
  if (auto s = identity(body, l, r); !s) return s.error();
  if (auto s = take(scores(body, l.config->quality), r.scores); !s) return s.error();
  auto div = body.find("diversity");
  if (div == body.end()) return missing("diversity");
  if (auto s = take(unit_number(*div, "diversity"), r.diversity); !s) return s.error();
  if (auto s = take(embedding(body, l.config->episodes.max_embedding_dim), r.embedding); !s) return s.error();
  if (auto s = metadata(body, r); !s) return s.error();
  if (auto s = take(motion(body, l), r.motion); !s) return s.error();
  return r;
}

Result<validator::Motion> parse_motion_field(const json& body, const RequestLimits& l) {
  if (!body.is_object()) return invalid("", "the request body must be a JSON object");
  return motion(body, l);
}

}  // namespace han::gateway
