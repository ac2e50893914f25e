// Per-client token buckets (SPEC §9 capacity controls): `rate` tokens a second up to `burst`.
#pragma once

#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <string>

namespace han::gateway::http {

class RateLimiter {
 public:
  using Clock = std::chrono::steady_clock;
  RateLimiter(double rate_per_s, double burst) : rate_(rate_per_s), burst_(burst) {}

  /// Takes one token; when none is left, the whole seconds until one is (for `Retry-After`).
  std::optional<unsigned> take(const std::string& client, Clock::time_point now = Clock::now());

 private:
  struct Bucket {
    double tokens;
    Clock::time_point last;
  };
  const double rate_, burst_;
  std::mutex mu_;
  std::map<std::string, Bucket> buckets_;  // one per API key: bounded by the keys that exist
};

}  // namespace han::gateway::http
