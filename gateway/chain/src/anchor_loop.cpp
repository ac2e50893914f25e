#include "han/chain/anchor_loop.h"

#include <ctime>

namespace han::chain {

using registry::PublicationStatus;
using registry::publication_status_name;

namespace {

// A node or database that is away comes back by itself; anything else needs the operator.
AnchorLogLevel level_of(const Error& e) {
  const bool transient = e.code == "rpc_unreachable" || e.code == "rpc_http_status" || e.code == "db_busy";
  return transient ? AnchorLogLevel::warn : AnchorLogLevel::error;
}

}  // namespace

Result<std::unique_ptr<AnchorLoop>> AnchorLoop::start(registry::Registry& registry, PrivateKey sender,
                                                      AnchorLoopConfig config, AnchorLog log) {
  auto rpc = RpcClient::connect(config.rpc_url, config.rpc_timeout);
  if (!rpc) return rpc.error();
  return std::unique_ptr<AnchorLoop>(
      new AnchorLoop(registry, std::move(*rpc), std::move(sender), std::move(config), std::move(log)));
}

AnchorLoop::AnchorLoop(registry::Registry& registry, RpcClient rpc, PrivateKey sender, AnchorLoopConfig config,
                       AnchorLog log)
    : registry_(registry),
      rpc_(std::move(rpc)),
      sender_(std::move(sender)),
      config_(std::move(config)),
      log_(std::move(log)),
      thread_([this] { run(); }) {}

AnchorLoop::~AnchorLoop() { stop(); }

void AnchorLoop::stop() {
  {
    std::lock_guard lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void AnchorLoop::run() {
  std::unique_lock lock(mu_);
  while (!stop_) {
    lock.unlock();
    pass();
    lock.lock();
    cv_.wait_for(lock, config_.interval, [this] { return stop_.load(); });
  }
}

// This thread has no caller to throw to (std::terminate would end the gateway): whatever a step throws
// is logged, and the next pass goes on.
void AnchorLoop::pass() {
  failed_this_pass_ = false;
  try {
    steps(static_cast<std::uint64_t>(std::time(nullptr)));
    if (!failed_this_pass_ && !last_failure_.empty()) {
      log_(AnchorLogLevel::info, "anchor_recovered", {{"after", last_failure_}});
      last_failure_.clear();
    }
  } catch (const std::exception& e) {
    log_exception(e.what());
  } catch (...) {
    log_exception("unknown exception");
  }
}

void AnchorLoop::steps(std::uint64_t now) {
  if (!publisher_) {
    connect_and_resume(now);
    if (!publisher_) return;
  } else {
    poll_unfinished(now);
  }
  if (!stop_) publish_newest(now);
}

void AnchorLoop::log_exception(const char* what) noexcept {
  try {
    last_failure_ = "exception";
    log_(AnchorLogLevel::error, "anchor_exception", {{"what", what}});
  } catch (...) {  // the sink itself failed: nothing left to tell
  }
}

// The first time the node answers: the publisher (the node's chain id and the registry's domain checked),
// then the crash recovery of whatever a previous process recorded.
void AnchorLoop::connect_and_resume(std::uint64_t now) {
  auto created = Publisher::create(registry_, rpc_, sender_, config_.publisher);
  if (!created) return report(created.error(), "connect");
  publisher_.emplace(std::move(*created));
  log_(AnchorLogLevel::info, "anchor_connected",
       {{"sender", sender_.address().checksummed()},
        {"contract", registry_.config().domain.verifying_contract.checksummed()}});
  auto open = registry_.unfinished_publications();
  if (!open) return report(open.error(), "resume");
  if (auto s = publisher_->resume(now); !s) return report(s.error(), "resume");
  log_(AnchorLogLevel::info, "anchor_resumed", {{"unfinished", open->size()}});
  for (const auto& before : *open) {
    auto after = registry_.publication(before.tree_size);
    if (after && *after) log_status(before, (*after)->status);
  }
}

void AnchorLoop::log_status(const registry::Publication& before, PublicationStatus now_status) {
  if (now_status == before.status) return;
  log_(now_status == PublicationStatus::reverted ? AnchorLogLevel::error : AnchorLogLevel::info, "anchor_status",
       {{"treeSize", before.tree_size}, {"nonce", before.nonce},
        {"status", std::string(publication_status_name(now_status))}});
}

void AnchorLoop::poll_unfinished(std::uint64_t now) {
  auto open = registry_.unfinished_publications();
  if (!open) return report(open.error(), "poll");
  for (const auto& p : *open) {  // one at a time: a stuck one (nonce_consumed) does not hold up the others
    if (stop_) return;
    auto status = publisher_->advance(p.tree_size, now);
    if (!status) {
      report(status.error(), "poll");
      continue;
    }
    log_status(p, *status);
  }
}

// Only the newest checkpoint: its root covers every older one (they are consistent prefixes of it).
void AnchorLoop::publish_newest(std::uint64_t now) {
  auto latest = registry_.latest_checkpoint();
  if (!latest) return report(latest.error(), "publish");
  if (!*latest) return;  // nothing signed yet
  const registry::StoredCheckpoint& c = **latest;
  const std::uint64_t size = c.checkpoint.tree_size;
  if (size == 0 || size <= published_size_) return;
  auto existing = registry_.publication(size);
  if (!existing) return report(existing.error(), "publish");
  if (*existing) {  // published before a restart, or by `hanctl chain publish`: poll_unfinished follows it
    published_size_ = size;
    return;
  }
  auto status = publisher_->publish(c, now);
  if (!status) return report(status.error(), "publish");
  published_size_ = size;
  log_(AnchorLogLevel::info, "anchor_published",
       {{"treeSize", size}, {"rootHash", c.checkpoint.root_hash.hex()}, {"status", std::string(publication_status_name(*status))}});
}

void AnchorLoop::report(const Error& e, std::string_view step) {
  failed_this_pass_ = true;
  if (e.code == last_failure_) return;
  last_failure_ = e.code;
  log_(level_of(e), "anchor_failed",
       {{"step", std::string(step)}, {"error", e.code}, {"field", e.field}, {"detail", e.detail}});
}

}  // namespace han::chain
