// Crash-test writer: appends accepted episodes (with some credit purchases, veHAN events and
// checkpoints in between) in a loop, and after each committed append writes "index episodeHash\n" to the
// acknowledgement file in one write(). The crash test kills it with SIGKILL at random moments.
// With a LANE argument several writers share one database: even-numbered episodes are the same in every
// lane (each submitted by all of them at once), odd-numbered ones are the lane's own.
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "registry_fixture.h"

using namespace han;
using namespace han::registry;
using namespace han::registry::testing;

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: registry_crash_child DB ACKFILE [LANE]\n");
    return 2;
  }
  const std::uint64_t lane = argc == 4 ? std::stoull(argv[3]) : 0;
  const RegistryConfig cfg = test_config();
  // db_busy: another writer held the lock past the registry's bounded wait (a slow machine, a sanitizer
  // build); a gateway answers 503 and its client retries, so the writer retries too.
  auto reg = Registry::open(argv[1], cfg);
  while (!reg && reg.error().code == "db_busy") reg = Registry::open(argv[1], cfg);
  if (!reg) {
    std::fprintf(stderr, "open: %s\n", reg.error().code.c_str());
    return 1;
  }
  const int ack = ::open(argv[2], O_WRONLY | O_CREAT | O_APPEND, 0600);
  if (ack < 0) return 1;
  const auto oracle = key_from_seed("oracle");
  const Address contributor = key_from_seed("crash contributor").address();
  auto signer = [&](const Bytes32& d) -> Result<std::vector<Signature>> { return std::vector<Signature>{sign_digest(oracle, d)}; };
  for (std::uint64_t i = (*reg)->log_size().value();; ++i) {
    const std::uint64_t t = kTge + i * 600;
    if (i % 5 == 0) (void)(*reg)->purchase_credits({"p" + std::to_string(i), contributor, uint256("1000000000000000000"), t});
    if (i % 40 == 0) {
      (void)(*reg)->apply_ve_event({"v" + std::to_string(i), VeEvent::Op::create, contributor, uint256(1000 + i), t + 30 * 86400, t});
    }
    const std::uint64_t episode = i % 2 == 0 ? i : i + (lane << 32);
    auto out = reserve_and_accept(**reg, make_request(episode, oracle, cfg.domain, contributor, t));
    if (!out && out.error().code == "db_busy") {
      --i;  // the same episode again
      continue;
    }
    if (!out) {
      std::fprintf(stderr, "accept %llu: %s %s\n", static_cast<unsigned long long>(i), out.error().code.c_str(),
                   out.error().detail.c_str());
      return 1;
    }
    if (!out->duplicate) {
      const std::string line = std::to_string(out->stored.log_index) + " " + out->stored.attestation.episode_hash.hex() + "\n";
      if (::write(ack, line.data(), line.size()) != static_cast<ssize_t>(line.size())) return 1;
    }
    if (i % 10 == 9) (void)(*reg)->make_checkpoint(t, signer);
  }
}
