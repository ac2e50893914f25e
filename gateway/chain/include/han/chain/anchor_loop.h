// Anchoring from a serving gateway (SPEC §8; `hanctl serve` with [chain] enabled, docs/chain.md "Anchoring
// from serve"): one background thread that keeps ProofRegistry up with the registry's newest signed
// LogCheckpoint through a Publisher, so that no outside scheduler is needed. Each pass (the first at once,
// then every `interval`):
// - until the node has answered once: Publisher::create (chain id and domain checked), then
//   Publisher::resume, the crash recovery (every recorded, unfinished publication advanced: its recorded
//   bytes re-sent, never a second nonce);
// - afterwards: every unfinished publication advanced (receipts polled, stale ones replaced, confirmed when
//   deep enough);
// - the newest signed checkpoint published when its tree size has no publication yet.
// The Publisher records each transaction before it is sent, so a kill at any moment publishes once. Nothing
// leaves the thread: errors and exceptions go to the log sink and the next pass tries again, so a node that
// is down never stops the gateway serving. One sender per key: enable it on one instance only.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include <nlohmann/json.hpp>

#include "han/chain/publisher.h"
#include "han/chain/rpc_client.h"
#include "han/registry/registry.h"

namespace han::chain {

struct AnchorLoopConfig {
  std::string rpc_url;  ///< http://HOST:PORT[/PATH]; its path is never logged (errors name HOST:PORT only)
  std::chrono::milliseconds rpc_timeout{10000};
  std::chrono::milliseconds interval{std::chrono::hours(1)};
  PublisherConfig publisher;
};

enum class AnchorLogLevel { info, warn, error };
/// One structured line per event: `msg` a stable name (anchor_connected, anchor_published, anchor_status,
/// anchor_failed, anchor_recovered, anchor_exception), `fields` safe to print (never a key or a password).
using AnchorLog = std::function<void(AnchorLogLevel level, std::string_view msg, nlohmann::json fields)>;

class AnchorLoop {
 public:
  /// Checks the URL (`invalid_rpc_url`) and starts the thread; nothing here needs the node. `registry` must
  /// outlive the loop; `log` is called from the loop's thread.
  static Result<std::unique_ptr<AnchorLoop>> start(registry::Registry& registry, PrivateKey sender,
                                                   AnchorLoopConfig config, AnchorLog log);
  ~AnchorLoop();  ///< stop()
  AnchorLoop(const AnchorLoop&) = delete;
  AnchorLoop& operator=(const AnchorLoop&) = delete;

  /// Wakes and joins the thread. A pass in progress stops before its next step; the step in progress
  /// (a few RPCs, each bounded by rpc_timeout) finishes first. Idempotent.
  void stop();

 private:
  AnchorLoop(registry::Registry& registry, RpcClient rpc, PrivateKey sender, AnchorLoopConfig config, AnchorLog log);
  void run();
  void pass();  ///< one pass; an exception is logged, never thrown
  void steps(std::uint64_t now);
  void log_exception(const char* what) noexcept;
  void connect_and_resume(std::uint64_t now);
  void poll_unfinished(std::uint64_t now);
  void publish_newest(std::uint64_t now);
  void log_status(const registry::Publication& before, registry::PublicationStatus now_status);
  /// Logs a failure once per error code in a row, so a node down for an hour is one line.
  void report(const Error& e, std::string_view step);

  registry::Registry& registry_;
  RpcClient rpc_;
  PrivateKey sender_;
  AnchorLoopConfig config_;
  AnchorLog log_;
  std::optional<Publisher> publisher_;  ///< set once the node answered (it points at rpc_ and sender_)
  std::uint64_t published_size_ = 0;   ///< the newest tree size known to have a publication
  std::string last_failure_;           ///< the error code last reported, "" after a clean pass
  bool failed_this_pass_ = false;
  std::mutex mu_;
  std::condition_variable cv_;
  std::atomic<bool> stop_{false};
  std::thread thread_;  ///< last: it starts once every member above exists
};

}  // namespace han::chain
