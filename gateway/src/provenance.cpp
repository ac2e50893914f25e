#include "provenance.h"

#include "han/eip712/oracle_types.h"

namespace han::gateway {

namespace {

Status check_window(std::uint64_t captured_at, const EpisodeLimits& limits, std::uint64_t now) {
  if (captured_at > now + limits.max_future_skew_s) {
    return make_error("captured_in_future",
                      "capturedAt is more than " + std::to_string(limits.max_future_skew_s) + " s in the future",
                      "capturedAt");
  }
  if (now > limits.max_capture_age_s && captured_at < now - limits.max_capture_age_s) {
    return make_error("capture_too_old",
                      "capturedAt is older than " + std::to_string(limits.max_capture_age_s) + " s", "capturedAt");
  }
  return ok_status();
}

}  // namespace

Result<Address> check_provenance(const EpisodeRequest& r, const Bytes32& episode_hash, const eip712::Domain& domain,
                                 const BoundTo& bound_to, const EpisodeLimits& limits, std::uint64_t now) {
  const eip712::EpisodeSubmission s{episode_hash, r.contributor, eip712::task_id(r.task), r.captured_at};
  auto device = recover_signer(eip712::digest(s, domain), r.submission_signature);
  if (!device) {
    return make_error("invalid_submission_signature", "submissionSignature: " + device.error().detail,
                      "submissionSignature");
  }
  auto bound = bound_to(*device);
  if (!bound) return bound.error();
  if (!*bound) {
    return make_error("device_not_bound",
                      "the signing device " + device->checksummed() + " is not bound to any contributor",
                      "submissionSignature");
  }
  if (**bound != r.contributor) {
    return make_error("device_contributor_mismatch",
                      "the signing device " + device->checksummed() + " is bound to another contributor",
                      "contributor");
  }
  if (auto w = check_window(r.captured_at, limits, now); !w) return w.error();
  return *device;
}

Result<Address> check_provenance(const EpisodeRequest& r, const Bytes32& episode_hash, const registry::Registry& reg,
                                 const EpisodeLimits& limits, std::uint64_t now) {
  return check_provenance(r, episode_hash, reg.config().domain,
                          [&reg](const Address& device) { return reg.device_contributor(device); }, limits, now);
}

}  // namespace han::gateway
