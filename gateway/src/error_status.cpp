// One table from library error codes to HTTP statuses (SPEC §2: 400 bad input, 401/403 provenance).
#include <map>

#include "han/gateway/pipeline.h"

namespace han::gateway {

int status_for(const Error& e) {
  static const std::map<std::string, int> kStatus = {
      {"invalid_submission_signature", 401}, {"device_not_bound", 403},  {"device_contributor_mismatch", 403},
      {"captured_in_future", 403},           {"capture_too_old", 403},   {"not_found", 404},
      {"signing_conflict", 409},             {"db_busy", 503},           {"rejected", 422},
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
