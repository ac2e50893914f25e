// bench_gateway: episodes/s through HTTP (the real server, pipeline, gate, registry, signer on a socket)
// beside the gate-only rate on the same machine with the same number of workers, then GET req/s for reads.
//   ./build/bench/bench_gateway [EPISODES=8] [WORKERS=cores] [FRAMES=90]
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "han/eip712/hash.h"
#include "han/eip712/oracle_types.h"
#include "han/gateway/http/server.h"
#include "han/gateway/pipeline.h"
#include "han/gateway/signer.h"
#include "han/validator/motion_io.h"
#include "http_client.h"

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;
namespace gw = han::gateway;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// `count` distinct CSV motions: the first `frames` rows of the bundled walk, the first root x moved by i nm.
std::vector<std::string> motions(std::size_t count, std::size_t frames) {
  std::ifstream in(std::string(HAN_SOURCE_DIR) + "/robots/unitree_g1/samples/walk_0.5.csv");
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line) && rows.size() < frames;) rows.push_back(line);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < count; ++i) {
    const auto comma = rows[0].find(',');
    char x[64];
    std::snprintf(x, sizeof x, "%.17g", std::stod(rows[0].substr(0, comma)) + static_cast<double>(i) * 1e-9);
    std::string csv = x + rows[0].substr(comma) + "\n";
    for (std::size_t r = 1; r < rows.size(); ++r) csv += rows[r] + "\n";
    out.push_back(std::move(csv));
  }
  return out;
}

template <typename F>
double parallel(unsigned threads, std::size_t jobs, F job) {
  std::atomic<std::size_t> next{0};
  const auto t0 = Clock::now();
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) {
    pool.emplace_back([&] {
      for (std::size_t i = 0; (i = next++) < jobs;) job(i);
    });
  }
  for (auto& t : pool) t.join();
  return since(t0);
}

std::uint64_t now_s() { return static_cast<std::uint64_t>(std::time(nullptr)); }

}  // namespace

int main(int argc, char** argv) {
  const std::size_t episodes = argc > 1 ? std::stoul(argv[1]) : 8;
  const unsigned workers = argc > 2 ? std::stoul(argv[2]) : std::max(1u, std::thread::hardware_concurrency());
  const std::size_t frames = argc > 3 ? std::stoul(argv[3]) : 90;
  const auto dir = std::filesystem::temp_directory_path() / ("han_bench_gateway_" + std::to_string(::getpid()));
  auto config = gw::load_gateway_config().value();
  config.server.listen = "127.0.0.1:0";
  config.server.validator_workers = workers;
  config.server.queue_capacity = static_cast<unsigned>(episodes + 8);
  config.server.queue_per_key = static_cast<unsigned>(episodes + 8);
  config.server.rate_per_s = 1e9;
  config.server.rate_burst = 1000000;
  auto handle = gw::open_gateway(dir.string(), config);
  if (!handle) {
    std::fprintf(stderr, "open_gateway: %s\n", handle.error().detail.c_str());
    return 2;
  }
  const auto csvs = motions(episodes, frames);
  std::printf("bench_gateway: %zu distinct %zu-frame walks, %u workers, %u cores\n", episodes, frames, workers,
              std::thread::hardware_concurrency());

  // 1. The gate alone on the same motions and threads.
  han::validator::MotionLimits limits;
  std::vector<han::validator::Motion> parsed;
  for (const auto& c : csvs) parsed.push_back(han::validator::parse_motion_csv(c, 30, limits).value());
  han::validator::GateOptions opts;
  opts.keep_series = false;
  const double gate_s = parallel(workers, episodes, [&](std::size_t i) { (void)handle->gate->run(parsed[i], opts); });
  std::printf("gate only:     %7.3f episodes/s (%.2f s)\n", episodes / gate_s, gate_s);

  // 2. The same work through HTTP: bind a device, submit signed episodes from `workers` clients.
  gw::http::ServerDeps deps;
  deps.config = config.server;
  deps.registry = handle->registry.get();
  deps.gate = handle->gate.get();
  const gw::Pipeline& p = *handle->pipeline;
  deps.episodes.submit_episode = [&p](const json& j) { return p.submit_episode(j); };
  deps.episodes.attestation = [&p](std::string_view h) { return p.attestation(h); };
  deps.episodes.latest_checkpoint = [&p] { return p.latest_checkpoint(); };
  deps.episodes.make_checkpoint = [&p] { return p.make_checkpoint(); };
  auto server = gw::http::Server::start(std::move(deps)).value();
  const std::string key = "bench-ingest-key-0123456789abcdef";
  (void)handle->registry->add_api_key("bench", han::registry::Role::admin, key, now_s());
  const auto domain = handle->registry->config().domain;
  const auto contributor = han::PrivateKey::generate(), device = han::PrivateKey::generate();
  han::eip712::DeviceBinding b{device.address(), contributor.address(), now_s()};
  (void)handle->registry->bind_device(b, han::sign_digest(contributor, han::eip712::digest(b, domain)));
  std::vector<std::string> bodies, hashes;
  for (std::size_t i = 0; i < episodes; ++i) {
    han::eip712::EpisodeSubmission s{han::validator::episode_hash(parsed[i]), contributor.address(),
                                     han::eip712::task_id("walk_forward"), now_s()};
    hashes.push_back(s.episode_hash.hex());
    bodies.push_back(json{{"robot", "unitree_g1"}, {"task", "walk_forward"}, {"contributor", contributor.address().checksummed()},
                          {"capturedAt", s.captured_at}, {"motionCsv", csvs[i]}, {"fps", 30},
                          {"submissionSignature", han::sign_digest(device, han::eip712::digest(s, domain)).hex()},
                          {"scores", {{"V1", 0.9}, {"V2", 0.8}, {"V3", 0.7}}}, {"diversity", 0.5}}.dump());
  }
  std::atomic<int> created{0};
  const double http_s = parallel(workers, episodes, [&](std::size_t i) {
    han::test::HttpClient c("127.0.0.1", server->port());
    if (c.post("/v1/episodes", bodies[i], key).status == 201) ++created;
  });
  std::printf("through HTTP:  %7.3f episodes/s (%.2f s, %d of %zu answered 201) = %.2f x gate only\n", episodes / http_s,
              http_s, created.load(), episodes, gate_s / http_s);

  // 3. Reads: attestations (with a proof) and the checkpoint, from 4 keep-alive clients.
  (void)p.make_checkpoint();
  const std::size_t reads = 4000;
  for (const char* what : {"/v1/attestations/{hash}", "/v1/log/checkpoint"}) {
    std::atomic<std::size_t> next{0};
    const auto t0 = Clock::now();
    std::vector<std::thread> clients;
    for (int t = 0; t < 4; ++t) {
      clients.emplace_back([&] {
        han::test::HttpClient c("127.0.0.1", server->port());
        for (std::size_t i = 0; (i = next++) < reads;) {
          const std::string path = what[4] == 'a' ? "/v1/attestations/" + hashes[i % hashes.size()] : std::string(what);
          (void)c.get(path);
        }
      });
    }
    for (auto& t : clients) t.join();
    std::printf("GET %-24s %8.0f req/s (4 clients, keep-alive)\n", what, reads / since(t0));
  }
  server->shutdown();
  std::filesystem::remove_all(dir);
  return 0;
}
