// Signs a checkpoint every `interval` when the log grew, at least once a day regardless (SPEC §7), and
// once more on stop, so a clean shutdown leaves every acknowledged leaf under a signed checkpoint.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>

#include "han/gateway/answer.h"
#include "han/registry/registry.h"

namespace han::gateway::http {

class CheckpointTimer {
 public:
  CheckpointTimer(const registry::Registry& registry, std::function<Answer()> make_checkpoint, std::uint64_t interval_s);
  ~CheckpointTimer();
  void stop();

 private:
  void loop();
  void tick(bool force);  ///< sign_if_grown; an exception is logged, never thrown
  void sign_if_grown(bool force);

  const registry::Registry& registry_;
  std::function<Answer()> make_;
  const std::chrono::seconds interval_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::uint64_t signed_size_ = UINT64_MAX;  // unknown until the first tick
  std::chrono::steady_clock::time_point last_;
  std::thread thread_;
};

}  // namespace han::gateway::http
