// Publisher crash test (issue 8): `hanctl chain publish` is killed with SIGKILL between sending its
// transaction and seeing the receipt (the node holds it unmined); a second run publishes the checkpoint
// exactly once: one CheckpointAnchored event, one transaction from the sender, the recorded hash mined.
// Also when the node lost the transaction meanwhile: the restart sends the recorded bytes again.
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>

#include "chain_suite.h"
#include "han/eip712/keystore.h"

namespace han::test {
namespace {

using registry::PublicationStatus;
using registry::testing::TempDir;

class PublisherCrash : public ChainE2E {
 protected:
  void write_key(const TempDir& dir, const std::string& name, const PrivateKey& key) {
    const std::string password = "pw-" + name;
    const auto ks = eip712::encrypt_keystore(key, password, {1024, 8, 1});
    for (const auto& [file, text] : {std::pair{name + ".json", ks.dump()}, std::pair{name + ".pw", password}}) {
      std::ofstream(dir.file(file)) << text;
      ::chmod(dir.file(file).c_str(), 0600);
    }
  }

  /// Starts `hanctl chain publish` on the registry in `dir` (stdout/stderr into dir/out-N.txt).
  pid_t start_publish(const TempDir& dir, int run) {
    return spawn({HAN_HANCTL, "chain", "publish", "--db", dir.file("reg.db"), "--rpc", g->node.url(),
                  "--keystore", dir.file("sender.json"), "--password-file", dir.file("sender.pw"),
                  "--oracle-keystore", dir.file("o0.json"), "--oracle-password-file", dir.file("o0.pw"),
                  "--oracle-keystore", dir.file("o1.json"), "--oracle-password-file", dir.file("o1.pw"),
                  "--confirmations", "1", "--timeout", "60"},
                 dir.file("out-" + std::to_string(run) + ".txt"));
  }

  /// Waits (bounded) until the registry shows a pending publication and the node holds its transaction.
  std::optional<registry::Publication> wait_pending(const TempDir& dir, const Address& sender, pid_t pid) {
    for (int i = 0; i < 600; ++i) {
      int status = 0;
      if (waitpid(pid, &status, WNOHANG) == pid) {
        ADD_FAILURE() << "hanctl exited early: " << slurp(dir.file("out-1.txt"));
        return std::nullopt;
      }
      auto reg = registry::Registry::open_read_only(dir.file("reg.db"));
      if (reg.ok()) {
        auto open = (*reg)->unfinished_publications();
        const auto pending = g->rpc->transaction_count(sender, "pending").value();
        const auto latest = g->rpc->transaction_count(sender, "latest").value();
        if (open.ok() && !open->empty() && pending > latest) return open->front();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ADD_FAILURE() << "no pending publication within 60 s";
    return std::nullopt;
  }

  /// Runs the crash scenario; `lose_tx` drops the transaction from the node's pool before the restart.
  void crash_and_restart(bool lose_tx) {
    TempDir dir;
    const std::uint64_t leaves = lose_tx ? 4 : 6;
    { auto reg = registry_with(dir, static_cast<int>(leaves), lose_tx ? 21 : 20); }
    PrivateKey sender = PrivateKey::generate();
    fund(*g->rpc, sender.address());
    write_key(dir, "sender", sender);
    write_key(dir, "o0", g->oracles[0]);
    write_key(dir, "o1", g->oracles[1]);
    const auto nonce_before = g->rpc->transaction_count(sender.address(), "latest").value();

    set_automine(*g->rpc, false);
    const pid_t first = start_publish(dir, 1);
    const auto pending = wait_pending(dir, sender.address(), first);
    ::kill(first, SIGKILL);
    EXPECT_EQ(wait_exit(first), 128 + SIGKILL);
    ASSERT_TRUE(pending);
    EXPECT_EQ(pending->status, PublicationStatus::pending);
    ASSERT_EQ(pending->attempts.size(), 1u);
    if (lose_tx) {
      ASSERT_TRUE(g->rpc->call("hardhat_dropTransaction", {pending->attempts[0].tx_hash.hex()}).value().get<bool>());
    }
    set_automine(*g->rpc, true);
    mine(*g->rpc);  // mines what the node still holds

    const pid_t second = start_publish(dir, 2);
    EXPECT_EQ(wait_exit(second), 0) << slurp(dir.file("out-2.txt"));
    auto reg = registry::Registry::open_read_only(dir.file("reg.db")).value();
    const auto done = reg->publication(leaves).value();
    ASSERT_TRUE(done);
    EXPECT_EQ(done->status, PublicationStatus::confirmed);
    EXPECT_EQ(done->attempts.size(), 1u) << "the restart re-used the recorded transaction";
    EXPECT_EQ(done->tx_hash, pending->attempts[0].tx_hash);
    EXPECT_EQ(anchors_at(leaves), 1u) << "published exactly once";
    EXPECT_EQ(g->rpc->transaction_count(sender.address(), "latest").value(), nonce_before + 1)
        << "one transaction from the sender";
    EXPECT_EQ(chain::anchored_root(*g->rpc, g->proof_registry, leaves).value(),
              reg->checkpoint_at(leaves).value()->checkpoint.root_hash);
  }
};

TEST_F(PublisherCrash, KilledBetweenSendAndReceiptPublishesOnce) { crash_and_restart(false); }

TEST_F(PublisherCrash, KilledAndTransactionLostIsResentOnce) { crash_and_restart(true); }

}  // namespace
}  // namespace han::test
