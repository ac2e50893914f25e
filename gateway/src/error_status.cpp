// One table from library error codes to HTTP statuses (SPEC §2: 400 bad input, 401/403 provenance).
#include <map>

#include "han/gateway/pipeline.h"

namespace han::gateway {

int status_for(const Error& e) {
  static const std::map<std::string, int> kStatus = {
      {"invalid_submission_signature", 401}, {"device_not_bound", 403},  {"device_contributor_mismatch", 403},
      {"captured_in_future", 403},           {"capture_too_old", 403},   {"not_found", 404},
      {"signing_conflict", 409},             {"db_busy", 503},           {"rejected", 422},
      {"reservation_differs", 409},
      // registry: the ledgers, devices, keys and the log (the HTTP endpoints besides episodes)
      {"unauthorized", 401},                 {"invalid_binding_signature", 401},     {"claims_disabled", 403},
      {"device_already_bound", 409},         {"lock_exists", 409},       {"no_lock", 409},
      {"lock_expired", 409},                 {"lock_not_expired", 409},  {"unlock_not_later", 409},
      {"event_id_conflict", 409},            {"key_id_exists", 409},     {"out_of_order", 409},
      {"zero_amount", 400},                  {"amount_overflow", 400},   {"unlock_too_far", 400},
      {"unlock_in_past", 400},               {"not_whole_credits", 400}, {"credits_overflow", 400},
      {"missing_event_id", 400},             {"missing_signature", 400}, {"index_out_of_range", 400},
      {"size_out_of_range", 400},            {"domain_mismatch", 400},   {"weak_api_key", 400},
      // quorum (cosign*): too few co-signatures; a co-signer's refusals
      {"quorum_not_met", 503},               {"attestation_differs", 409}, {"checkpoint_differs", 409},
      {"log_fork", 409},                     {"entries_missing", 409},   {"timestamp_skew", 409},
      {"too_many_entries", 413},
  };
  if (auto it = kStatus.find(e.code); it != kStatus.end()) return it->second;
  // Every reader's code for malformed input (request fields, motions, embeddings, hashes).
  static const char* kBadInputPrefixes[] = {"missing_field", "unknown_field", "invalid_", "motion_", "embedding_",
                                            "episode_hash_mismatch", "unknown_robot"};
  for (const char* p : kBadInputPrefixes) {
    if (e.code.rfind(p, 0) == 0) return 400;
  }
  return 500;
}

}  // namespace han::gateway
