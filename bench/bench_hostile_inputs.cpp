// Hostile inputs of about 1 MB through the typed-data path that `hanctl hash-typed` takes (strict JSON
// parse, then hash_typed_data), and a large JSON motion through the SAX motion reader (issue 9, defects 1
// and 10). Prints seconds per input and the answer (digest or error code); compare with the bare
// nlohmann::json::parse of the same bytes, measured in the same run.
//
//   ./build/bench/bench_hostile_inputs [motion-megabytes, default 64]
//
// Peak memory of the motion reader is measured from outside: /usr/bin/time -v build/gateway/hanctl
// hash-motion FILE (see docs/fuzzing.md).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "han/eip712/json_strict.h"
#include "han/eip712/typed_data.h"
#include "han/validator/motion_io.h"

namespace {

using Clock = std::chrono::steady_clock;

double seconds(const std::function<void()>& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

std::string doc(const std::string& types, const std::string& message) {
  return R"({"types":)" + types + R"(,"primaryType":"T","domain":{"name":"D"},"message":)" + message + "}";
}

std::string fields_json(std::size_t n, const std::string& type) {
  std::string out = "[";
  for (std::size_t i = 0; i < n; ++i) out += (i ? "," : "") + ("{\"name\":\"f" + std::to_string(i) + "\",\"type\":\"" + type + "\"}");
  return out + "]";
}

std::string keys_json(std::size_t n) {
  std::string out = "{";
  for (std::size_t i = 0; i < n; ++i) out += (i ? "," : "") + ("\"f" + std::to_string(i) + "\":1");
  return out + "}";
}

struct Case {
  const char* name;
  std::string text;
};

std::vector<Case> typed_cases() {
  std::vector<Case> c;
  c.push_back({"uint256 + 500000 x []", doc(R"({"T":[{"name":"x","type":"uint256)" + repeat("[]", 500000) + R"("}]})",
                                            R"({"x":[]})")});
  c.push_back({"struct of 40000 fields", doc("{\"T\":" + fields_json(40000, "uint8") + "}", keys_json(40000))});
  c.push_back({"256 fields, 80000 message keys", doc("{\"T\":" + fields_json(256, "uint8") + "}", keys_json(80000))});
  c.push_back({"uint8[] of 450000 elements", doc(R"({"T":[{"name":"x","type":"uint8[]"}]})",
                                                 "{\"x\":[" + repeat("1,", 449999) + "1]}")});
  c.push_back({"string of 1 MB", doc(R"({"T":[{"name":"x","type":"string"}]})",
                                     "{\"x\":\"" + std::string(1000000, 'a') + "\"}")});
  c.push_back({"500000 nested [", std::string(500000, '[') + std::string(500000, ']')});
  std::string chain = "{";
  for (int i = 0; i < 255; ++i)
    chain += "\"S" + std::to_string(i) + "\":" + fields_json(60, "S" + std::to_string(i + 1)) + ",";
  chain += "\"S255\":[{\"name\":\"x\",\"type\":\"uint8\"}]}";
  c.push_back({"256 structs x 60 fields chained", R"({"types":)" + chain +
                                                      R"(,"primaryType":"S0","domain":{"name":"D"},"message":{}})"});
  return c;
}

void bench_typed() {
  std::printf("%-34s %9s %12s %12s  %s\n", "typed-data input", "bytes", "json::parse", "hash-typed", "answer");
  for (const auto& c : typed_cases()) {
    const double bare = seconds([&] { auto d = nlohmann::json::parse(c.text, nullptr, false); (void)d; });
    std::string answer;
    const double ours = seconds([&] {
      auto d = han::eip712::parse_json_strict(c.text);
      if (!d) {
        answer = d.error().code;
        return;
      }
      auto h = han::eip712::hash_typed_data(*d);
      answer = h ? "digest " + h->digest.hex().substr(0, 10) + "…" : h.error().code;
    });
    std::printf("%-34s %9zu %10.4f s %10.4f s  %s\n", c.name, c.text.size(), bare, ours, answer.c_str());
  }
}

void bench_motion(std::size_t megabytes) {
  han::validator::Motion m;
  m.fps = 240;
  han::validator::MotionFrame f;
  f.root_pos = {0.1234567891234, -0.0234567891234, 0.7834567891234};
  f.root_quat_wxyz = {1, 0, 0, 0};
  for (int j = 0; j < 29; ++j) f.joints.push_back(0.123456789012345 + j * 1e-3);
  std::string one = han::validator::write_motion_json({240, 29, {f, f}});
  const std::size_t per_frame = (one.size() - 20) / 2;
  const std::size_t frames = megabytes * 1000000 / per_frame;
  m.frames.assign(frames, f);
  const std::string text = han::validator::write_motion_json(m);
  han::validator::MotionLimits lim;
  lim.max_bytes = text.size() + 1;
  lim.max_duration_s = 1e6;
  const double bare = seconds([&] { auto d = nlohmann::json::parse(text, nullptr, false); (void)d; });
  std::string answer;
  const double ours = seconds([&] {
    auto r = han::validator::parse_motion_json(text, lim);
    answer = r ? std::to_string(r->frames.size()) + " frames" : r.error().code;
  });
  std::printf("\nJSON motion, %zu bytes (%zu frames): json::parse (DOM) %.3f s, parse_motion_json (SAX) %.3f s: %s\n",
              text.size(), frames, bare, ours, answer.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  bench_typed();
  bench_motion(argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 64);
  return 0;
}
