// The validator workers: a fixed number of threads and a bounded queue, with a bound per client too.
// Admission never blocks and never grows a backlog: a full queue is 503, a client over its share 429.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace han::gateway::http {

class WorkPool {
 public:
  enum class Admit { ok, queue_full, client_full, stopping };

  /// `capacity`: jobs waiting (all clients); `per_client`: jobs waiting or running per client id.
  WorkPool(unsigned workers, std::size_t capacity, std::size_t per_client);
  ~WorkPool();
  WorkPool(const WorkPool&) = delete;
  WorkPool& operator=(const WorkPool&) = delete;

  Admit try_submit(const std::string& client, std::function<void()> job);
  /// Refuses new jobs, runs every admitted one to the end, joins the workers.
  void drain();

  std::size_t waiting() const;
  std::size_t running() const;

 private:
  struct Job {
    std::string client;
    std::function<void()> run;
  };
  void work();

  const std::size_t capacity_, per_client_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Job> queue_;
  std::map<std::string, std::size_t> per_client_load_;
  std::size_t running_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace han::gateway::http
