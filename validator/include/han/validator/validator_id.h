// SPEC §5.5: validatorId = keccak256 over the validator version, MuJoCo's version string, the robot
// model's bytes, the robot profile's bytes and the canonical JSON of the controller and gate parameters. The parts are shown by
// GET /v1/validator so an auditor can re-run the gate and get the same numbers.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "han/eip712/bytes.h"

namespace han::validator {

/// The validator's own version (bumped whenever the gate's numbers can change).
inline constexpr const char* kValidatorVersion = "han-validator/0.4.0";

struct ValidatorIdParts {
  std::string validator_version;
  std::string mujoco_version;    ///< mj_versionString()
  std::string robot_name;
  Bytes32 model_hash;            ///< keccak256 of the MJCF bytes
  Bytes32 profile_hash;          ///< keccak256 of the robot profile bytes
  std::string params_json;       ///< canonical JSON (sorted keys, no spaces) of controller + gate params
  Bytes32 id;
};

/// Preimage: "HNVALIDATOR2", then for each of version, mujoco version, model bytes, profile bytes,
/// params JSON a big-endian u32 length followed by the bytes.
ValidatorIdParts make_validator_id(const std::string& robot_name, const Bytes& model_bytes,
                                   const Bytes& profile_bytes, const nlohmann::json& params);

/// JSON for GET /v1/validator: {validatorId, validatorVersion, mujocoVersion, robot, modelKeccak,
/// profileKeccak, params}.
nlohmann::json to_json(const ValidatorIdParts& p);

}  // namespace han::validator
