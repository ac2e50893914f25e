// WorkPool: one mutex; jobs run outside it.
#include "work_pool.h"

namespace han::gateway::http {

WorkPool::WorkPool(unsigned workers, std::size_t capacity, std::size_t per_client)
    : capacity_(capacity), per_client_(per_client) {
  if (workers == 0) workers = 1;
  for (unsigned i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
}

WorkPool::~WorkPool() { drain(); }

WorkPool::Admit WorkPool::try_submit(const std::string& client, std::function<void()> job) {
  {
    std::lock_guard lock(mu_);
    if (stopping_) return Admit::stopping;
    auto& load = per_client_load_[client];
    if (load >= per_client_) return Admit::client_full;
    if (queue_.size() >= capacity_) return Admit::queue_full;
    ++load;
    queue_.push_back({client, std::move(job)});
  }
  cv_.notify_one();
  return Admit::ok;
}

void WorkPool::work() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mu_);
      cv_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping and nothing left: admitted work is never dropped
      job = std::move(queue_.front());
      queue_.pop_front();
      ++running_;
    }
    job.run();
    std::lock_guard lock(mu_);
    --running_;
    auto it = per_client_load_.find(job.client);
    if (it != per_client_load_.end() && --it->second == 0) per_client_load_.erase(it);
  }
}

void WorkPool::drain() {
  {
    std::lock_guard lock(mu_);
    stopping_ = true;
  }
  cv_.notify_all();
  for (auto& t : threads_) {
    if (t.joinable()) t.join();
  }
}

std::size_t WorkPool::waiting() const {
  std::lock_guard lock(mu_);
  return queue_.size();
}

std::size_t WorkPool::running() const {
  std::lock_guard lock(mu_);
  return running_;
}

}  // namespace han::gateway::http
