// bench_gateway: episodes/s through HTTP (the real server, pipeline, gate, registry, signer on a socket)
// beside the gate-only rate on the same machine with the same number of workers, then GET req/s for reads.
//   ./build/bench/bench_gateway [EPISODES=8] [WORKERS=cores] [FRAMES=90] [--db postgresql://URI [--instances N]]
// With --db, N gateway instances (each its own data dir holding the same oracle key, its own registry
// connection, gate workers and HTTP server; in this process) share one PostgreSQL database, which must start
// empty; the WORKERS are split between them, and the episodes go round-robin to the instances.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "bench_args.h"
#include "han/eip712/hash.h"
#include "han/eip712/oracle_types.h"
#include "han/gateway/http/serve.h"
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

struct Options {
  std::size_t episodes = 8, frames = 90;
  unsigned workers = std::max(1u, std::thread::hardware_concurrency()), instances = 1;
  std::string db;
};

Options parse_options(int argc, char** argv) {
  Options o;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--db" && i + 1 < argc) {
      o.db = argv[++i];
    } else if (a == "--instances" && i + 1 < argc) {
      o.instances = static_cast<unsigned>(han::bench::count_arg("bench_gateway", "--instances", argv[++i], 1, 64));
    } else {
      positional.push_back(a);
    }
  }
  if (positional.size() > 0) o.episodes = han::bench::count_arg("bench_gateway", "EPISODES", positional[0], 1, 1000000);
  if (positional.size() > 1) o.workers = static_cast<unsigned>(han::bench::count_arg("bench_gateway", "WORKERS", positional[1], 1, 1024));
  if (positional.size() > 2) o.frames = han::bench::count_arg("bench_gateway", "FRAMES", positional[2], 10, 100000);
  return o;
}

// The first instance's data dir gets the development oracle key; the others a copy of it (one key, as
// several instances on one database must have).
void copy_oracle_key(const std::filesystem::path& from, const std::filesystem::path& to) {
  namespace fs = std::filesystem;
  fs::create_directories(to / "han-gateway");
  fs::permissions(to / "han-gateway", fs::perms::owner_all, fs::perm_options::replace);
  for (const char* f : {"oracle.keystore.json", "oracle.password"}) {
    fs::copy_file(from / "han-gateway" / f, to / "han-gateway" / f, fs::copy_options::overwrite_existing);
    fs::permissions(to / "han-gateway" / f, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
  }
}

struct Instance {
  gw::GatewayHandle handle;
  std::unique_ptr<gw::http::Server> server;
};

// `o.instances` gateways on one database (the SQLite file of the first data dir, or o.db), each serving.
std::vector<Instance> start_instances(const Options& o, gw::GatewayConfig config, const std::filesystem::path& dir) {
  config.server.validator_workers = std::max(1u, (o.workers + o.instances - 1) / o.instances);
  std::vector<Instance> out;
  for (unsigned k = 0; k < o.instances; ++k) {
    const auto data_dir = dir / ("gw" + std::to_string(k));
    if (k > 0) copy_oracle_key(dir / "gw0", data_dir);
    auto handle = gw::open_gateway(data_dir.string(), config, false, o.db);
    if (!handle) {
      std::fprintf(stderr, "open_gateway: %s: %s\n", handle.error().code.c_str(), handle.error().detail.c_str());
      std::exit(2);
    }
    auto server = gw::http::Server::start(gw::http::server_deps(config.server, *handle));
    if (!server) {
      std::fprintf(stderr, "server: %s\n", server.error().detail.c_str());
      std::exit(2);
    }
    out.push_back({std::move(*handle), std::move(*server)});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse_options(argc, argv);
  if (o.instances < 1 || (o.instances > 1 && o.db.empty())) {
    std::fprintf(stderr, "bench_gateway: --instances N > 1 needs --db postgresql://URI (one SQLite file, one instance)\n");
    return 2;
  }
  const std::size_t episodes = o.episodes;
  const unsigned workers = o.workers;
  const auto dir = std::filesystem::temp_directory_path() / ("han_bench_gateway_" + std::to_string(::getpid()));
  auto config = gw::load_gateway_config().value();
  config.server.listen = "127.0.0.1:0";
  config.server.queue_capacity = static_cast<unsigned>(episodes + 8);
  config.server.queue_per_key = static_cast<unsigned>(episodes + 8);
  config.server.rate_per_s = 1e9;
  config.server.rate_burst = 1000000;
  auto instances = start_instances(o, config, dir);
  const gw::GatewayHandle* handle = &instances[0].handle;
  const auto csvs = motions(episodes, o.frames);
  std::printf("bench_gateway: %zu distinct %zu-frame walks, %u workers, %u cores, %u instance(s) on %s\n", episodes,
              o.frames, workers, std::thread::hardware_concurrency(), o.instances,
              o.db.empty() ? "SQLite" : "PostgreSQL");

  // 1. The gate alone on the same motions and threads.
  han::validator::MotionLimits limits;
  std::vector<han::validator::Motion> parsed;
  for (const auto& c : csvs) parsed.push_back(han::validator::parse_motion_csv(c, 30, limits).value());
  han::validator::GateOptions opts;
  opts.keep_series = false;
  const double gate_s = parallel(workers, episodes, [&](std::size_t i) { (void)handle->gate->run(parsed[i], opts); });
  std::printf("gate only:     %7.3f episodes/s (%.2f s)\n", episodes / gate_s, gate_s);

  // 2. The same work through HTTP: bind a device, submit signed episodes from `workers` clients, round-robin
  // over the instances.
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
  const double http_s = parallel(std::max(workers, o.instances), episodes, [&](std::size_t i) {
    han::test::HttpClient c("127.0.0.1", instances[i % instances.size()].server->port());
    if (c.post("/v1/episodes", bodies[i], key).status == 201) ++created;
  });
  std::printf("through HTTP:  %7.3f episodes/s (%.2f s, %d of %zu answered 201) = %.2f x gate only\n", episodes / http_s,
              http_s, created.load(), episodes, gate_s / http_s);
  const auto* server = instances[0].server.get();
  const gw::Pipeline& p = *handle->pipeline;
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
  for (auto& in : instances) in.server->shutdown();
  instances.clear();
  std::filesystem::remove_all(dir);
  return 0;
}
