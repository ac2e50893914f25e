// A `hanctl serve` process for the quorum and anchoring tests: its own data dir (the oracle key written from
// a given PrivateKey), its own environment (HAN_* overrides on top of this process's), started on a loopback
// port read from its `listening on` line, stopped with SIGTERM (or SIGKILL for "down"); and the requests
// they send it (a signed episode of the bundled walk, a device binding).
#pragma once

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "chain_fixture.h"
#include "han/eip712/hash.h"
#include "han/eip712/keystore.h"
#include "han/validator/motion_io.h"
#include "http_client.h"
#include "registry_fixture.h"

extern char** environ;

namespace han::test {

/// Runs `args` with `env` added to this process's environment; output into `out_file`.
inline pid_t spawn_env(const std::vector<std::string>& args, const std::map<std::string, std::string>& env,
                       const std::string& out_file) {
  std::vector<std::string> vars;
  for (char** e = environ; *e; ++e) {
    const std::string v(*e);
    if (!env.count(v.substr(0, v.find('=')))) vars.push_back(v);
  }
  for (const auto& [k, v] : env) vars.push_back(k + "=" + v);
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv, envp;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    for (const auto& v : vars) envp.push_back(const_cast<char*>(v.c_str()));
    argv.push_back(nullptr);
    envp.push_back(nullptr);
    FILE* f = std::fopen(out_file.c_str(), "a");
    if (f) {
      dup2(fileno(f), 1);
      dup2(fileno(f), 2);
    }
    execve(argv[0], argv.data(), envp.data());
    _exit(127);
  }
  return pid;
}

/// Runs `args` to the end; its exit code and output.
inline std::pair<int, std::string> run_env(const std::vector<std::string>& args,
                                           const std::map<std::string, std::string>& env, const std::string& out_file) {
  std::remove(out_file.c_str());
  const int code = wait_exit(spawn_env(args, env, out_file));
  return {code, slurp(out_file)};
}

inline void write_private(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  ::chmod(path.c_str(), 0600);
}

class GatewayNode {
 public:
  GatewayNode(const PrivateKey& key, bool cosigner) : cosigner_(cosigner) {
    data_dir_ = dir_.file("data");
    const std::string priv = data_dir_ + "/han-gateway";
    std::filesystem::create_directories(priv);
    ::chmod(data_dir_.c_str(), 0700);
    ::chmod(priv.c_str(), 0700);
    write_private(priv + "/oracle.keystore.json", eip712::encrypt_keystore(key, "node-pw", {1024, 8, 1}).dump());
    write_private(priv + "/oracle.password", "node-pw");
    address_ = key.address();
  }
  ~GatewayNode() { stop(); }

  std::map<std::string, std::string> env;

  /// `hanctl apikey create` for `role`: the key.
  std::string api_key(const std::string& role) {
    auto [code, out] = run_env({HAN_HANCTL, "apikey", "create", "--data-dir", data_dir_, "--role", role}, env,
                               dir_.file("apikey.txt"));
    EXPECT_EQ(code, 0) << out;
    std::smatch m;
    const std::regex key_line("(han_[0-9a-f]{64})");
    return std::regex_search(out, m, key_line) ? m[1].str() : std::string();
  }

  /// Starts the server (on `port_` again after a restart) and waits for its `listening on` line.
  void start() {
    const std::string log = dir_.file("serve.log");
    std::ofstream(log, std::ios::app) << "\n--- start ---\n";
    const auto offset = slurp(log).size();
    std::vector<std::string> args = {HAN_HANCTL, "serve", "--data-dir", data_dir_, "--listen",
                                     "127.0.0.1:" + std::to_string(port_)};
    if (cosigner_) args.push_back("--cosigner");
    pid_ = spawn_env(args, env, log);
    const std::regex listening("listening on http://127\\.0\\.0\\.1:([0-9]+)");
    for (int i = 0; i < 1200; ++i) {
      std::smatch m;
      const std::string text = slurp(log).substr(offset);
      if (std::regex_search(text, m, listening)) {
        port_ = static_cast<unsigned short>(std::stoi(m[1].str()));
        return;
      }
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ADD_FAILURE() << "serve did not start:\n" << slurp(log).substr(offset);
  }

  /// SIGTERM (drains) or SIGKILL; returns the exit status.
  int stop(int sig = SIGTERM) {
    if (pid_ < 0) return -1;
    ::kill(pid_, sig);
    const int code = wait_exit(pid_);
    pid_ = -1;
    return code;
  }

  const Address& address() const { return address_; }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_); }
  unsigned short port() const { return port_; }
  std::string db() const { return data_dir_ + "/han-gateway/registry.db"; }
  std::string log() const { return slurp(dir_.file("serve.log")); }
  std::string file(const std::string& name) const { return dir_.file(name); }

 private:
  registry::testing::TempDir dir_;
  std::string data_dir_;
  bool cosigner_ = false;
  Address address_;
  pid_t pid_ = -1;
  unsigned short port_ = 0;
};

/// A request to a served gateway, with `Bearer key` when given.
inline HttpReply call(const GatewayNode& n, const std::string& method, const std::string& path,
                      const nlohmann::json& body = nullptr, const std::string& key = {}) {
  HttpClient c("127.0.0.1", n.port());
  std::map<std::string, std::string> h;
  if (!key.empty()) h["Authorization"] = "Bearer " + key;
  return c.request(method, path, body.is_null() ? std::string() : body.dump(), h);
}

/// The first `frames` frames of the bundled walk (another count: another episode).
inline std::string walk_frames(std::size_t frames) {
  std::ifstream in(std::string(HAN_SOURCE_DIR) + "/robots/unitree_g1/samples/walk_0.5.csv");
  std::string out, line;
  for (std::size_t i = 0; i < frames && std::getline(in, line); ++i) out += line + "\n";
  return out;
}

/// A POST /v1/episodes body of those frames, signed by `device` for `contributor` under `domain`.
inline nlohmann::json signed_episode(std::size_t frames, const PrivateKey& device, const Address& contributor,
                                     const eip712::Domain& domain) {
  const std::string csv = walk_frames(frames);
  const auto motion = validator::parse_motion_csv(csv, 30, {}).value();
  const auto now = static_cast<std::uint64_t>(std::time(nullptr));
  const eip712::EpisodeSubmission s{validator::episode_hash(motion), contributor, eip712::task_id("walk_forward"), now};
  return {{"robot", "unitree_g1"}, {"task", "walk_forward"}, {"contributor", contributor.checksummed()},
          {"capturedAt", now}, {"motionCsv", csv}, {"fps", 30},
          {"submissionSignature", sign_digest(device, eip712::digest(s, domain)).hex()},
          {"scores", {{"V1", 0.9}, {"V2", 0.8}, {"V3", 0.7}}}, {"diversity", 0.5}};
}

/// A POST /v1/devices body: `device` bound to `contributor`, signed by the contributor.
inline nlohmann::json device_binding(const PrivateKey& device, const PrivateKey& contributor,
                                     const eip712::Domain& domain) {
  const eip712::DeviceBinding b{device.address(), contributor.address(), static_cast<std::uint64_t>(std::time(nullptr))};
  return {{"typedData", eip712::to_typed_data(b, domain)},
          {"signature", sign_digest(contributor, eip712::digest(b, domain)).hex()}};
}

}  // namespace han::test
