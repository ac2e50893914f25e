// SPEC §5.5 validatorId: length-prefixed parts hashed with keccak256.
#include "han/validator/validator_id.h"
#include "mujoco_env.h"

#include <mujoco/mujoco.h>

#include "han/eip712/hash.h"

namespace han::validator {
namespace {

void append_part(Bytes& out, ByteView part) {
  const auto n = static_cast<std::uint32_t>(part.size());
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(n >> shift));
  append(out, part);
}

ByteView view_of(const std::string& s) { return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()}; }

}  // namespace

ValidatorIdParts make_validator_id(const std::string& robot_name, const Bytes& model_bytes,
                                   const Bytes& profile_bytes, const nlohmann::json& params) {
  ValidatorIdParts p;
  p.validator_version = kValidatorVersion;
  p.mujoco_version = mj_versionString();
  p.robot_name = robot_name;
  p.model_hash = keccak256(ByteView(model_bytes.data(), model_bytes.size()));
  p.profile_hash = keccak256(ByteView(profile_bytes.data(), profile_bytes.size()));
  p.params_json = params.dump();  // nlohmann objects are key-sorted: canonical for our plain data
  Bytes pre;
  const std::string tag = "HNVALIDATOR2";
  append(pre, view_of(tag));
  append_part(pre, view_of(p.validator_version));
  append_part(pre, view_of(p.mujoco_version));
  append_part(pre, ByteView(model_bytes.data(), model_bytes.size()));
  append_part(pre, ByteView(profile_bytes.data(), profile_bytes.size()));
  append_part(pre, view_of(p.params_json));
  p.id = keccak256(ByteView(pre.data(), pre.size()));
  return p;
}

nlohmann::json to_json(const ValidatorIdParts& p) {
  return {{"validatorId", p.id.hex()},
          {"validatorVersion", p.validator_version},
          {"mujocoVersion", p.mujoco_version},
          {"robot", p.robot_name},
          {"modelKeccak", p.model_hash.hex()},
          {"profileKeccak", p.profile_hash.hex()},
          {"params", nlohmann::json::parse(p.params_json)}};
}

}  // namespace han::validator
