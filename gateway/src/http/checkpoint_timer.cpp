#include "checkpoint_timer.h"

#include "han/gateway/http/json_log.h"

namespace han::gateway::http {

namespace {
constexpr std::chrono::hours kAtLeastEvery{24};
}

CheckpointTimer::CheckpointTimer(const registry::Registry& registry, std::function<Answer()> make_checkpoint,
                                 std::uint64_t interval_s)
    : registry_(registry),
      make_(std::move(make_checkpoint)),
      interval_(std::max<std::uint64_t>(1, interval_s)),
      last_(std::chrono::steady_clock::now()),
      thread_([this] { loop(); }) {}

CheckpointTimer::~CheckpointTimer() { stop(); }

void CheckpointTimer::stop() {
  {
    std::lock_guard lock(mu_);
    if (stop_) return;
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  tick(false);
}

void CheckpointTimer::loop() {
  std::unique_lock lock(mu_);
  while (!stop_) {
    cv_.wait_for(lock, interval_, [this] { return stop_; });
    if (stop_) return;
    lock.unlock();
    tick(std::chrono::steady_clock::now() - last_ >= kAtLeastEvery);
    lock.lock();
  }
}

void CheckpointTimer::tick(bool force) {
  try {
    sign_if_grown(force);
  } catch (const std::exception& e) {
    // This thread has no caller to throw to: an exception would end the process (std::terminate). The
    // next tick tries again.
    log_json(spdlog::level::err, "checkpoint_exception", {{"what", e.what()}});
  }
}

// `force`: a day went by; sign even an unchanged tree (the registry returns the existing checkpoint
// when one exists for this size, so nothing is ever signed twice for one size).
void CheckpointTimer::sign_if_grown(bool force) {
  auto size = registry_.log_size();
  if (!size) return;
  if (!force && *size == signed_size_) return;
  if (!force && signed_size_ == UINT64_MAX) {
    auto latest = registry_.latest_checkpoint();
    if (latest && *latest && (*latest)->checkpoint.tree_size == *size) {
      signed_size_ = *size;
      return;
    }
  }
  if (*size == 0 && !force) return;
  const Answer a = make_();
  if (a.status >= 300) {
    log_json(spdlog::level::warn, "checkpoint_failed", {{"status", a.status}, {"error", a.body.value("error", "")}});
    return;
  }
  signed_size_ = *size;
  last_ = std::chrono::steady_clock::now();
  log_json(spdlog::level::info, "checkpoint", {{"treeSize", a.body.value("treeSize", *size)}});
}

}  // namespace han::gateway::http
