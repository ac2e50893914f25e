#include "metrics.h"

#include <prometheus/text_serializer.h>

namespace han::gateway::http {

namespace {

using prometheus::Histogram;

Histogram::BucketBoundaries latency_buckets() {
  return {0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 5, 10, 30, 60};
}

prometheus::Histogram& single_histogram(prometheus::Registry& reg, const std::string& name, const std::string& help,
                                        Histogram::BucketBoundaries buckets) {
  return prometheus::BuildHistogram().Name(name).Help(help).Register(reg).Add({}, std::move(buckets));
}

prometheus::Gauge& single_gauge(prometheus::Registry& reg, const std::string& name, const std::string& help) {
  return prometheus::BuildGauge().Name(name).Help(help).Register(reg).Add({});
}

// The band label: the band's name when the answer has one, else its number.
std::string band_label(const nlohmann::json& body) {
  const auto it = body.find("band");
  if (it == body.end()) return body.value("error", std::string()) == "rejected" ? "reject" : "unknown";
  if (it->is_string()) return it->get<std::string>();
  if (it->is_number_integer()) return std::to_string(it->get<int>());
  return "unknown";
}

// A signed physics number from the answer's `metrics` (the attestation's PhysicsMetrics), scaled back.
std::optional<double> metric(const nlohmann::json& body, const char* key, double scale) {
  const auto m = body.find("metrics");
  if (m == body.end() || !m->is_object()) return std::nullopt;
  const auto v = m->find(key);
  if (v == m->end() || !v->is_number()) return std::nullopt;
  return v->get<double>() / scale;
}

// The method label: the verbs the API serves, every other token (Beast accepts any) one "other", so that
// a client cannot mint series ("-" is a request that could not be parsed). HEAD is served (by the GET
// routes), so it is its own label: probes that send HEAD stay apart from the junk methods that are all 405.
const std::string& method_label(const std::string& method) {
  static const std::string kKnown[] = {"GET", "HEAD", "POST", "-"};
  static const std::string kOther = "other";
  for (const auto& m : kKnown) {
    if (method == m) return m;
  }
  return kOther;
}

// The gate's numbers of every submission it ran, accepted or rejected: a rejected episode was measured too,
// and a shift in what is rejected is what an operator watches these for.
bool gated(int status) { return status == 201 || status == 422; }

std::string gated_help(const char* what, const char* unit) {
  return std::string(what) + " the gate measured on each submitted episode it ran, accepted (201) or rejected (422); "
         "a 200 replay is not gated again (" + unit + ")";
}

}  // namespace

Metrics::Metrics(Probes probes)
    : probes_(std::move(probes)),
      reg_(std::make_shared<prometheus::Registry>()),
      requests_(prometheus::BuildCounter().Name("han_http_requests_total").Help("HTTP requests by route, method and status").Register(*reg_)),
      latency_(prometheus::BuildHistogram().Name("han_http_request_duration_seconds").Help("HTTP request latency by route").Register(*reg_)),
      episodes_(prometheus::BuildCounter().Name("han_episodes_total").Help("Answered episode submissions by band and status").Register(*reg_)),
      refusals_(prometheus::BuildCounter().Name("han_overload_refusals_total").Help("Requests refused with 429/503 by reason").Register(*reg_)),
      mpjpe_(single_histogram(*reg_, "han_episode_mpjpe_mm", gated_help("MPJPE", "mm"), {10, 20, 30, 40, 50, 60, 80, 100, 150, 200, 400})),
      skate_(single_histogram(*reg_, "han_episode_foot_skate_cm_s", gated_help("Foot skate", "cm/s"), {0.5, 1, 2, 3, 5, 8, 12, 20, 40})),
      validator_(single_histogram(*reg_, "han_validator_seconds", "Wall time of one pooled validator job", latency_buckets())),
      waiting_(single_gauge(*reg_, "han_validation_queue_depth", "Validation jobs waiting for a worker")),
      running_(single_gauge(*reg_, "han_validation_running", "Validation jobs running")),
      log_size_(single_gauge(*reg_, "han_log_size", "Leaves in the verifiable log")),
      signatures_(single_gauge(*reg_, "han_oracle_signatures_made", "Signatures the oracle signer has made since start")) {}

void Metrics::request(const std::string& route, const std::string& method, int status, double seconds) {
  requests_.Add({{"route", route}, {"method", method_label(method)}, {"status", std::to_string(status)}}).Increment();
  latency_.Add({{"route", route}}, latency_buckets()).Observe(seconds);
}

void Metrics::episode(int status, const nlohmann::json& body) {
  episodes_.Add({{"band", band_label(body)}, {"status", std::to_string(status)}}).Increment();
  if (!gated(status)) return;
  if (auto v = metric(body, "mpjpeMicrometers", 1000)) mpjpe_.Observe(*v);
  if (auto v = metric(body, "footSkateMicrometersPerSecond", 10000)) skate_.Observe(*v);
}

void Metrics::validator_seconds(double seconds) { validator_.Observe(seconds); }

void Metrics::refusal(const std::string& reason) { refusals_.Add({{"reason", reason}}).Increment(); }

std::string Metrics::text() {
  if (probes_.queue_waiting) waiting_.Set(static_cast<double>(probes_.queue_waiting()));
  if (probes_.queue_running) running_.Set(static_cast<double>(probes_.queue_running()));
  if (probes_.log_size) log_size_.Set(static_cast<double>(probes_.log_size()));
  if (probes_.signatures_made) signatures_.Set(static_cast<double>(probes_.signatures_made()));
  return prometheus::TextSerializer().Serialize(reg_->Collect());
}

}  // namespace han::gateway::http
