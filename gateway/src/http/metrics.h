// GET /metrics: the Prometheus families the gateway exports (prometheus-cpp core, text format).
// Labels are bounded: routes are patterns, never raw paths ("unmatched" for 404/405, "unparsed" for a
// request that could not be read); methods are GET, HEAD, POST or "other"; no key or address is ever a label.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>
#include <prometheus/counter.h>
#include <prometheus/family.h>
#include <prometheus/gauge.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>

namespace han::gateway::http {

class Metrics {
 public:
  /// Values read at scrape time (queue depth, log size, the signer's count).
  struct Probes {
    std::function<std::size_t()> queue_waiting, queue_running;
    std::function<std::uint64_t()> log_size, signatures_made;
  };
  explicit Metrics(Probes probes);

  void request(const std::string& route, const std::string& method, int status, double seconds);
  /// One answered POST /v1/episodes: its band and status; the gate's numbers of a 201 or a 422 (a 200
  /// answers a stored attestation, gated when it was first accepted).
  void episode(int status, const nlohmann::json& body);
  void validator_seconds(double seconds);
  void refusal(const std::string& reason);  ///< 429/503 by reason (rate, client queue, queue, draining)

  std::string text();

 private:
  Probes probes_;
  std::shared_ptr<prometheus::Registry> reg_;
  prometheus::Family<prometheus::Counter>& requests_;
  prometheus::Family<prometheus::Histogram>& latency_;
  prometheus::Family<prometheus::Counter>& episodes_;
  prometheus::Family<prometheus::Counter>& refusals_;
  prometheus::Histogram& mpjpe_;
  prometheus::Histogram& skate_;
  prometheus::Histogram& validator_;
  prometheus::Gauge& waiting_;
  prometheus::Gauge& running_;
  prometheus::Gauge& log_size_;
  prometheus::Gauge& signatures_;
};

}  // namespace han::gateway::http
