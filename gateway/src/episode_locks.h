// Internal: one lock per episodeHash in flight, so concurrent submissions of the same episode queue behind
// the first and then find its attestation (one gate run, one signature), while different episodes never
// wait for each other.
#pragma once

#include <map>
#include <memory>
#include <mutex>

#include "han/eip712/bytes.h"

namespace han::gateway {

class EpisodeLocks {
 public:
  class Guard {
   public:
    Guard(EpisodeLocks& owner, const Bytes32& key);
    ~Guard();
    Guard(const Guard&) = delete;
    Guard& operator=(const Guard&) = delete;

   private:
    EpisodeLocks& owner_;
    Bytes32 key_;
    std::shared_ptr<std::mutex> mu_;
  };

 private:
  struct Entry {
    std::shared_ptr<std::mutex> mu = std::make_shared<std::mutex>();
    int users = 0;
  };
  std::mutex map_mu_;
  std::map<Bytes32, Entry> held_;
};

inline EpisodeLocks::Guard::Guard(EpisodeLocks& owner, const Bytes32& key) : owner_(owner), key_(key) {
  {
    std::lock_guard lock(owner_.map_mu_);
    Entry& e = owner_.held_[key_];
    ++e.users;
    mu_ = e.mu;
  }
  mu_->lock();
}

inline EpisodeLocks::Guard::~Guard() {
  mu_->unlock();
  std::lock_guard lock(owner_.map_mu_);
  auto it = owner_.held_.find(key_);
  if (--it->second.users == 0) owner_.held_.erase(it);
}

}  // namespace han::gateway
