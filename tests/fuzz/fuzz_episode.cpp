// libFuzzer target: the episode request reader (gateway/src/episode_request.cpp, SPEC §2 step 1) on a JSON
// body, as POST /v1/episodes and POST /v1/validate read it, with the default gateway config and the G1's
// 29 joints. Invariants beyond no crash / no sanitizer report: every refusal has a code; an accepted
// request written back as JSON reads to the same request (the motion to the same episodeHash).
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

#include "episode_request.h"
#include "han/validator/robot.h"

namespace {

namespace gw = han::gateway;
namespace hv = han::validator;
using nlohmann::json;

const gw::RequestLimits& limits() {
  static const gw::GatewayConfig config;
  static const gw::RequestLimits l = [] {
    std::ifstream in(std::string(HAN_SOURCE_DIR) + "/robots/unitree_g1/profile.json");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto profile = hv::parse_robot_profile(text);
    if (!profile) __builtin_trap();
    return gw::RequestLimits{&config, profile->joints};
  }();
  return l;
}

json written_back(const gw::EpisodeRequest& r) {
  json j = {{"robot", r.robot}, {"task", r.task}, {"contributor", r.contributor.checksummed()},
            {"capturedAt", r.captured_at}, {"submissionSignature", r.submission_signature.hex()},
            {"scores", r.scores}, {"diversity", r.diversity},
            {"motion", json::parse(hv::write_motion_json(r.motion, limits().joint_names))}};
  if (!r.embedding.empty()) j["embedding"] = r.embedding;
  if (r.claimed_hash) j["episodeHash"] = r.claimed_hash->hex();
  if (!r.physics.is_null()) j["physics"] = r.physics;
  const std::pair<const char*, const std::string*> texts[] = {
      {"source", &r.source}, {"embodiment", &r.embodiment}, {"scene", &r.scene}, {"taskDescription", &r.task_description}};
  for (const auto& [key, value] : texts) {
    if (!value->empty()) j[key] = *value;
  }
  return j;
}

bool same(const gw::EpisodeRequest& a, const gw::EpisodeRequest& b) {
  return a.robot == b.robot && a.task == b.task && a.contributor == b.contributor && a.captured_at == b.captured_at &&
         a.submission_signature.hex() == b.submission_signature.hex() && a.scores == b.scores &&
         a.diversity == b.diversity && a.embedding == b.embedding && a.claimed_hash == b.claimed_hash &&
         a.physics == b.physics && a.source == b.source && a.embodiment == b.embodiment && a.scene == b.scene &&
         a.task_description == b.task_description && hv::episode_hash(a.motion) == hv::episode_hash(b.motion);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto body = json::parse(std::string_view(reinterpret_cast<const char*>(data), size), nullptr, false);
  if (body.is_discarded() || !body.is_object()) return 0;  // json_object_body's 400 before any of this
  auto motion = gw::parse_motion_field(body, limits());
  if (!motion && motion.error().code.empty()) __builtin_trap();
  auto request = gw::parse_episode_request(body, limits());
  if (!request) {
    if (request.error().code.empty()) __builtin_trap();
    return 0;
  }
  if (!motion || hv::episode_hash(*motion) != hv::episode_hash(request->motion)) __builtin_trap();
  auto again = gw::parse_episode_request(written_back(*request), limits());
  if (!again || !same(*request, *again)) __builtin_trap();
  return 0;
}
