// Internal: SPEC §2 step 1 — an episode request JSON, schema-checked and bounded, into typed values.
//
// {robot, task, contributor, capturedAt, motion (SPEC §4.1 JSON) | motionCsv + fps, episodeHash?,
//  submissionSignature, scores {name: [0,1]}, diversity [0,1], embedding? [numbers], physics? {…},
//  source?, embodiment?, scene?, taskDescription?}
// Errors: `missing_field`, `invalid_field`, `unknown_field` or the motion reader's code, field = the
// request path (e.g. "motion.frames[3].joints[2]", "scores.V1").
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "han/eip712/secp256k1.h"
#include "han/gateway/config.h"
#include "han/validator/motion_io.h"

namespace han::gateway {

struct EpisodeRequest {
  std::string robot;
  std::string task;
  Address contributor;
  std::uint64_t captured_at = 0;
  validator::Motion motion;
  std::optional<Bytes32> claimed_hash;
  Signature submission_signature;
  std::map<std::string, double> scores;
  double diversity = 0;
  std::vector<float> embedding;
  nlohmann::json physics;  ///< submitted physics numbers (object or null): only compared and flagged
  std::string source, embodiment, scene, task_description;
};

/// What step 1 needs besides the request: the config's limits and scores, the robot's joints.
struct RequestLimits {
  const GatewayConfig* config = nullptr;
  std::vector<std::string> joint_names;
};

Result<EpisodeRequest> parse_episode_request(const nlohmann::json& body, const RequestLimits& limits);
/// Only the motion of a body: `motion` (SPEC §4.1 JSON) or `motionCsv` + `fps` (POST /v1/validate).
Result<validator::Motion> parse_motion_field(const nlohmann::json& body, const RequestLimits& limits);

}  // namespace han::gateway
