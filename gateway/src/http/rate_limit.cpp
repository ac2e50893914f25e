#include "rate_limit.h"

#include <algorithm>
#include <cmath>

namespace han::gateway::http {

std::optional<unsigned> RateLimiter::take(const std::string& client, Clock::time_point now) {
  std::lock_guard lock(mu_);
  auto [it, fresh] = buckets_.try_emplace(client, Bucket{burst_, now});
  Bucket& b = it->second;
  if (!fresh) {
    const double dt = std::chrono::duration<double>(now - b.last).count();
    b.tokens = std::min(burst_, b.tokens + std::max(0.0, dt) * rate_);
    b.last = now;
  }
  if (b.tokens >= 1) {
    b.tokens -= 1;
    return std::nullopt;
  }
  if (rate_ <= 0) return 60u;
  return static_cast<unsigned>(std::max(1.0, std::ceil((1 - b.tokens) / rate_)));
}

}  // namespace han::gateway::http
