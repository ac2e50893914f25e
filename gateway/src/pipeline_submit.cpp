// SPEC §2 steps 1–11 for one episode: parse, hash, provenance, duplicate and novelty, gate, quality, band,
// then reserve → sign → accept (capacity, attestation, log, eligibility) and answer.
#include <cmath>
#include <initializer_list>
#include <limits>
#include <set>
#include <type_traits>

#include "episode_request.h"
#include "han/eip712/oracle_types.h"
#include "han/gateway/log_json.h"
#include "han/gateway/request_fields.h"
#include "cosign_client.h"
#include "pipeline_impl.h"
#include "pipeline_steps.h"
#include "provenance.h"
#include "quality.h"

namespace han::gateway {

namespace {

using nlohmann::json;

// Submitted physics numbers are never trusted: each one given is compared with the gate's and flagged when
// it differs by more than 5 %.
std::vector<std::string> compare_physics(const json& submitted, const eip712::PhysicsMetrics& ours) {
  std::vector<std::string> flags;
  if (!submitted.is_object()) return flags;
  const json mine = physics_json(ours);
  for (const auto& [key, v] : submitted.items()) {
    auto it = mine.find(key);
    if (it == mine.end()) continue;
    bool same = false;
    if (v.is_boolean() && it->is_boolean()) same = v == *it;
    if (v.is_number() && it->is_number()) {
      const double a = v.get<double>(), b = it->get<double>();
      same = std::isfinite(a) && std::fabs(a - b) <= 0.05 * std::max(std::fabs(b), 1.0);
    }
    if (!same) flags.push_back("submitted_physics_differs:" + key);
  }
  return flags;
}

registry::EpisodeMeta meta_of(const Assessed& a) {
  const EpisodeRequest& r = a.request;
  registry::EpisodeMeta m;
  m.source = r.source;
  m.task = r.task;
  m.embodiment = r.embodiment;
  m.robot_name = r.robot;
  m.num_frames = static_cast<std::int64_t>(r.motion.frames.size());
  m.task_description = r.task_description;
  m.scene = r.scene;
  m.submission_sig = Bytes(r.submission_signature.bytes.begin(), r.submission_signature.bytes.end());
  m.device = a.device;
  m.captured_at = r.captured_at;
  return m;
}

registry::GateMetrics metrics_of(const validator::GateResult& g) {
  return {g.survived, g.tracked_s, g.mpjpe_mm, g.foot_skate_cm_s, g.residual_g_mean, g.assist_g_mean};
}

// A metric as the reservation keeps it: JSON has no NaN or infinity (nlohmann writes null for both), so
// those are kept as the words JavaScript prints for them, and a retry records exactly the first value.
json metric_json(double x) {
  if (std::isfinite(x)) return x;
  if (std::isnan(x)) return "NaN";
  return x > 0 ? "Infinity" : "-Infinity";
}

std::optional<double> metric_of(const json& v) {
  if (v.is_number()) return v.get<double>();
  if (v.is_null() || v == "NaN") return std::numeric_limits<double>::quiet_NaN();  // null: the first form
  if (v == "Infinity") return std::numeric_limits<double>::infinity();
  if (v == "-Infinity") return -std::numeric_limits<double>::infinity();
  return std::nullopt;
}

// The gate metrics as a reservation keeps them, so that what is recorded on a retry is what the first
// attempt would have recorded.
json reserved_metrics_json(const registry::GateMetrics& m) {
  return {{"survived", m.survived},
          {"trackedS", metric_json(m.tracked_s)},
          {"mpjpeMm", metric_json(m.mpjpe_mm)},
          {"footSkateCmS", metric_json(m.foot_skate_cm_s)},
          {"residualFraction", metric_json(m.residual_fraction)},
          {"assistFraction", metric_json(m.assist_fraction)}};
}

// The numbers `fields` name, read from the object `j` by `read` (nullopt: a value that does not read).
// False when one is absent or does not read.
template <typename Read>
bool read_numbers(const json& j, std::initializer_list<std::pair<const char*, double*>> fields, Read read) {
  for (const auto& [key, field] : fields) {
    const std::optional<double> value = j.contains(key) ? read(j[key]) : std::nullopt;
    if (!value) return false;
    *field = *value;
  }
  return true;
}

std::optional<registry::GateMetrics> reserved_metrics_of(const json& j) {
  if (!j.is_object() || !j.contains("survived") || !j["survived"].is_boolean()) return std::nullopt;
  registry::GateMetrics m;
  m.survived = j["survived"].get<bool>();
  if (!read_numbers(j, {{"trackedS", &m.tracked_s}, {"mpjpeMm", &m.mpjpe_mm}, {"footSkateCmS", &m.foot_skate_cm_s},
                        {"residualFraction", &m.residual_fraction}, {"assistFraction", &m.assist_fraction}},
                    metric_of))
    return std::nullopt;
  return m;
}

// Eq. 1's factors as a reservation keeps them: the band multiplier from the band schedule of the gate that
// the attestation's validatorId stands for (the schedule is part of it), the task weight and diversity gain
// those the first attempt ran under, so that a retry on a reconfigured gateway records the weight the first
// attempt would have.
json reserved_weight_json(const registry::WeightFactors& w) {
  return {{"taskWeight", w.task_weight},
          {"diversityMultiplier", w.diversity_multiplier},
          {"bandMultiplier", w.band_multiplier}};
}

std::optional<registry::WeightFactors> reserved_weight_of(const json& j) {
  if (!j.is_object()) return std::nullopt;
  registry::WeightFactors w;
  const auto finite = [](const json& v) -> std::optional<double> {
    if (!v.is_number() || !std::isfinite(v.get<double>())) return std::nullopt;
    return v.get<double>();
  };
  if (!read_numbers(j, {{"taskWeight", &w.task_weight}, {"diversityMultiplier", &w.diversity_multiplier},
                        {"bandMultiplier", &w.band_multiplier}},
                    finite))
    return std::nullopt;
  return w;
}

// The gate's reasons as stored text (whatever the validator's reason type: text or {code, …}).
template <typename R>
std::string reason_text(const R& r) {
  if constexpr (std::is_convertible_v<R, std::string>) {
    return r;
  } else {
    return r.text();
  }
}

}  // namespace

namespace submit_steps {

RequestLimits request_limits(const Pipeline::Impl& p) {
  return {&p.deps.config, p.deps.gate->robot().profile.joints};
}


eip712::MotionAttestation attestation_of(const Assessed& a, std::uint64_t timestamp) {
  eip712::MotionAttestation m;
  m.episode_hash = a.episode_hash;
  m.contributor = a.request.contributor;
  m.task_id = eip712::task_id(a.request.task);
  m.quality_bps = eip712::quality_bps(a.quality);
  m.physics = a.physics;
  m.band = static_cast<std::uint8_t>(validator::band_number(a.gate.band));
  m.validator_id = a.gate.validator_id;
  m.timestamp = timestamp;
  return m;
}


// Steps 1–3. Nothing is recorded for any failure here.
Result<Assessed> parse_and_hash(const Pipeline::Impl& p, const json& body) {
  auto request = parse_episode_request(body, request_limits(p));
  if (!request) return request.error();
  Assessed a;
  a.episode_hash = validator::episode_hash(request->motion);
  if (request->claimed_hash && *request->claimed_hash != a.episode_hash) {
    return make_error("episode_hash_mismatch",
                      "episodeHash differs from the hash of the motion (" + a.episode_hash.hex() + ")", "episodeHash");
  }
  a.request = std::move(*request);
  return a;
}

Result<Assessed> admit(const Pipeline::Impl& p, const json& body) {
  auto a = parse_and_hash(p, body);
  if (!a) return a.error();
  auto device = check_provenance(a->request, a->episode_hash, *p.deps.registry, p.deps.config.episodes, p.now());
  if (!device) return device.error();
  a->device = *device;
  return a;
}

// Step 4: novelty against this node's corpus. After the gate passed (`hold`), the embedding stays held
// while the attempt runs (the Hold returned), so that a concurrent near-copy with another episodeHash is
// measured against it; an episode the gate rejects is measured only, never held.
Result<NoveltyIndex::Hold> novelty(Pipeline::Impl& p, Assessed& a, bool hold) {
  if (a.request.embedding.empty()) return NoveltyIndex::Hold();
  NoveltyIndex::Measured m;
  if (hold) {
    auto held = p.novelty.measure_and_hold(a.request.task, a.request.embedding);
    if (!held) return held.error();
    m = std::move(*held);
  } else {
    auto d = p.novelty.nearest_distance(a.request.task, a.request.embedding);
    if (!d) return d.error();
    m.d_min = *d;
  }
  a.novelty = novelty_from_distance(m.d_min, p.deps.config.quality.novelty_alpha);
  return std::move(m.hold);
}

// Step 5: the gate's numbers and band.
Status run_gate(const Pipeline::Impl& p, Assessed& a) {
  validator::GateOptions options;
  options.keep_series = false;
  auto gate = p.deps.gate->run(a.request.motion, options);
  if (!gate) return make_error("gate_failed", "the physics gate could not run: " + gate.error().detail, "motion");
  a.gate = std::move(*gate);
  const auto& g = a.gate;
  a.physics = eip712::PhysicsMetrics::from_gate(g.survived, g.tracked_s, g.mpjpe_mm, g.foot_skate_cm_s,
                                                g.residual_g_mean, g.assist_g_mean);
  a.metrics = metrics_of(g);
  a.flags = compare_physics(a.request.physics, a.physics);
  return ok_status();
}

// Step 6 (the novelty set): Q.
void score(const Pipeline::Impl& p, Assessed& a) {
  const QualityConfig& q = p.deps.config.quality;
  a.quality = quality(base_quality(a.request.scores, q), a.novelty, a.request.diversity, q);
}

// Steps 5 and 6 (the novelty already set).
Status gate_and_quality(const Pipeline::Impl& p, Assessed& a) {
  if (auto s = run_gate(p, a); !s) return s;
  score(p, a);
  return ok_status();
}

// Step 7, band 0: one rejection record per (episodeHash, validatorId), then 422.
Answer reject(const Pipeline::Impl& p, const Assessed& a) {
  registry::RejectRequest r;
  r.episode_hash = a.episode_hash;
  r.validator_id = a.gate.validator_id;
  r.contributor = a.request.contributor;
  r.meta = meta_of(a);
  r.metrics = a.metrics;
  r.quality = a.quality;
  r.novelty = a.novelty;
  r.band = 0;
  for (const auto& why : a.gate.reasons) r.reasons.push_back(reason_text(why));
  if (r.reasons.empty()) r.reasons.push_back("band_reject");
  r.recorded_at = p.now();
  if (auto s = p.deps.registry->record_rejection(r); !s) return answer_error(s.error());
  return Answer{422,
                {{"error", "rejected"},
                 {"detail", "the physics gate rejected the motion"},
                 {"field", "motion"},
                 {"reasons", a.gate.reasons.empty() ? json(r.reasons) : json(a.gate.reasons)},
                 {"band", 0},
                 {"metrics", physics_json(a.physics)}},
                {}};
}

// Steps 8–10: reserve the digest (reusing an earlier reservation's timestamp), sign only what the record
// allows, then accept in one transaction.
// The oracle signature(s) of a reserved attestation digest: this key alone, or m of the oracle set when
// this node leads a quorum (the co-signers re-derive it from `body` and the device's binding; fewer than m:
// quorum_not_met, nothing signed here).
Result<std::vector<Signature>> sign_attestation(const Pipeline::Impl& p, const Assessed& a,
                                                const eip712::MotionAttestation& att, const Bytes32& digest,
                                                const json& body) {
  if (!p.quorum.cosigners) return p.deps.signer->sign(digest);
  // The co-signers check the device's signature themselves, against this contributor-signed binding.
  auto bound = p.deps.registry->device_binding(a.device);
  if (!bound) return bound.error();
  if (!*bound) return make_error("device_not_bound", "the signing device is no longer bound", "submissionSignature");
  const json binding = {{"typedData", eip712::to_typed_data((*bound)->binding, p.domain())},
                        {"signature", (*bound)->signature.hex()}};
  const auto& c = *p.quorum.cosigners;
  // A co-signer of the previous version refuses a motionCsv without fps (it had no default): the rate this
  // leader read the motion at goes with it, so that a rolling upgrade keeps its quorum.
  const bool implicit_fps = body.contains("motionCsv") && !body.contains("fps");
  json with_fps;
  if (implicit_fps) (with_fps = body)["fps"] = a.request.motion.fps;
  return c.complete(c.attestation(implicit_fps ? with_fps : body, binding, eip712::to_typed_data(att, p.domain()),
                                  digest, a.novelty),
                    *p.deps.signer, digest);
}

// What a reservation keeps so that a retry (or another instance) signs the same message again: the
// attestation as typed data, the novelty and Q it was derived from (both vary with the corpus), the
// request's scores and diversity (what the co-signers derive Q and the weight from), and the gate run's
// metrics and weight factors (a retry on a reconfigured gate records the run its attestation's validatorId
// stands for).
std::string reservation_message(const Pipeline::Impl& p, const eip712::MotionAttestation& att, const Assessed& a) {
  return json{{"typedData", eip712::to_typed_data(att, p.domain())},
              {"quality", a.quality},
              {"novelty", a.novelty ? json(*a.novelty) : json(nullptr)},
              {"scores", a.request.scores},
              {"diversity", a.request.diversity},
              {"metrics", reserved_metrics_json(a.metrics)},
              {"weight", reserved_weight_json(a.weight)}}
      .dump();
}

// A request that is not the one reserved, in a field the signed message or the record rests on: its name.
std::optional<std::string> differing_field(const eip712::MotionAttestation& att, const json& doc, const Assessed& a) {
  if (att.contributor != a.request.contributor) return "contributor";
  if (att.task_id != eip712::task_id(a.request.task)) return "task";
  if (doc.value("scores", json()) != json(a.request.scores)) return "scores";
  if (doc.value("diversity", json()) != json(a.request.diversity)) return "diversity";
  return std::nullopt;
}

// The reserved gate metrics put back into `a`, and the submitted physics compared with the reserved
// attestation's (what is signed, whichever run the metrics come from). A reservation made before the
// message kept metrics leaves this run's (the same whenever the gate's validatorId is the reserved one).
Status restore_metrics(Assessed& a, const json& doc, const eip712::MotionAttestation& att) {
  a.flags = compare_physics(a.request.physics, att.physics);
  if (!doc.contains("metrics")) return ok_status();
  auto metrics = reserved_metrics_of(doc["metrics"]);
  if (!metrics) return make_error("reservation_unreadable", "the signing reservation's metrics cannot be read", "digest");
  a.metrics = *metrics;
  return ok_status();
}

registry::WeightFactors weight_of(const Pipeline::Impl& p, const Assessed& a, int band) {
  return weight_factors(a.request.task, a.request.diversity, band, p.deps.config.quality,
                        p.deps.gate->config().bands);
}

// The reserved weight factors put back into `a`. A reservation made before the message kept them gets this
// configuration's for the reserved band, as before (the same unless the gateway was reconfigured in between).
Status restore_weight(const Pipeline::Impl& p, Assessed& a, const json& doc, const eip712::MotionAttestation& att) {
  if (!doc.contains("weight")) {
    a.weight = weight_of(p, a, att.band);
    return ok_status();
  }
  auto weight = reserved_weight_of(doc["weight"]);
  if (!weight) return make_error("reservation_unreadable", "the signing reservation's weight cannot be read", "digest");
  a.weight = *weight;
  return ok_status();
}

// The attestation an earlier reservation was made for, its novelty, Q, gate metrics and weight factors put
// back into `a`.
// A request for another contributor, task, scores or diversity is refused naming the field; a reservation
// from before schema 4 kept only its timestamp, so the rest is derived again (and may differ:
// signing_conflict).
Result<eip712::MotionAttestation> reserved_attestation(const Pipeline::Impl& p, Assessed& a,
                                                       const registry::SigningReservation& r) {
  if (r.message.empty()) return attestation_of(a, r.timestamp);
  const json doc = json::parse(r.message, nullptr, false);
  if (!doc.is_object() || !doc.contains("typedData") || !doc.contains("quality") || !doc["quality"].is_number() ||
      !doc.contains("novelty") || !(doc["novelty"].is_null() || doc["novelty"].is_number()))
    return make_error("reservation_unreadable", "the signing reservation's message cannot be read", "digest");
  auto att = eip712::motion_attestation_from_typed_data(doc["typedData"], p.domain());
  if (!att)
    return make_error("reservation_unreadable", "the signing reservation's message: " + att.error().detail, "digest");
  if (auto field = differing_field(*att, doc, a))
    return make_error("reservation_differs", "this episode's attestation was reserved with another " + *field,
                      *field);
  if (auto s = restore_metrics(a, doc, *att); !s) return s.error();
  if (auto s = restore_weight(p, a, doc, *att); !s) return s.error();
  a.quality = doc["quality"].get<double>();
  a.novelty = doc["novelty"].is_null() ? std::nullopt : std::optional<double>(doc["novelty"].get<double>());
  return *att;
}

Result<registry::AcceptOutcome> attest(Pipeline::Impl& p, Assessed& a, const json& body) {
  registry::Registry& reg = *p.deps.registry;
  const ByteView subject = a.episode_hash.view();
  // What the registry would refuse to store (a non-finite Q, N or factor: 400 naming it) is never reserved.
  a.weight = weight_of(p, a, validator::band_number(a.gate.band));
  if (auto s = registry::check_scores(a.quality, a.novelty, a.weight); !s) return s.error();
  // One atomic step for every instance on this database: an earlier reservation (a retry's, or another
  // instance's attempt) wins, and its attestation is rebuilt exactly as it was reserved.
  auto att = attestation_of(a, p.now());
  auto reserved = reg.find_or_reserve_signing(registry::SigningKind::attestation, subject,
                                              eip712::digest(att, p.domain()), att.timestamp,
                                              reservation_message(p, att, a));
  if (!reserved) return reserved.error();
  if (!reserved->fresh) {
    auto earlier = reserved_attestation(p, a, *reserved);
    if (!earlier) return earlier.error();
    att = *earlier;
    if (eip712::digest(att, p.domain()) != reserved->digest)
      return make_error("signing_conflict", "a different digest was already reserved for this subject", "digest");
  }
  registry::AcceptRequest r;
  r.attestation = att;
  r.signatures = reserved->signatures;
  if (r.signatures.empty()) {
    auto sigs = sign_attestation(p, a, att, reserved->digest, body);
    if (!sigs) return sigs.error();
    r.signatures = std::move(*sigs);
  }
  r.meta = meta_of(a);
  r.metrics = a.metrics;
  r.quality = a.quality;
  r.novelty = a.novelty;
  r.near_duplicate = a.novelty && *a.novelty < p.deps.config.quality.near_duplicate_below;
  r.weight = a.weight;
  r.flags = a.flags;
  r.embedding = a.request.embedding;
  auto out = reg.accept_episode(r);
  if (!out) return out.error();
  if (!out->duplicate && !r.embedding.empty()) {
    // The corpus row is committed; a failure here only costs this episode's place in the live index
    // until the next start rebuilds it.
    (void)p.novelty.add(a.request.task, r.embedding);
  }
  return out;
}

Answer answer_stored(const Pipeline::Impl& p, const registry::StoredAttestation& s, int status) {
  auto body = p.stored_body(s);
  if (!body) return answer_error(body.error());
  return Answer{status, std::move(*body), {}};
}

}  // namespace submit_steps

Answer Pipeline::submit_episode(const nlohmann::json& request) const {
  using namespace submit_steps;
  if (is_cosigner()) return error_answer(409, "cosigner_mode", "a co-signer takes episodes only from its leader");
  auto admitted = admit(*impl_, request);
  if (!admitted) return answer_error(admitted.error());
  Assessed& a = *admitted;
  // Step 4: the same episode again answers what was stored. Concurrent copies queue here.
  EpisodeLocks::Guard guard(impl_->locks, a.episode_hash);
  auto known = impl_->deps.registry->find_attestation(a.episode_hash);
  if (!known) return answer_error(known.error());
  if (*known) return answer_stored(*impl_, **known, 200);
  if (auto s = run_gate(*impl_, a); !s) return answer_error(s.error());
  const bool rejected = a.gate.band == validator::Band::reject;
  auto held = novelty(*impl_, a, !rejected);  // released when this attempt ends, after `attest` added it
  if (!held) return answer_error(held.error());
  score(*impl_, a);
  if (rejected) return reject(*impl_, a);
  auto out = attest(*impl_, a, request);
  if (!out && out.error().code == "signing_conflict") {
    // Another attempt (this instance's or another's on the same database) was recorded first.
    auto stored = impl_->deps.registry->find_attestation(a.episode_hash);
    if (stored && *stored) return answer_stored(*impl_, **stored, 200);
  }
  if (!out) return answer_error(out.error());
  return answer_stored(*impl_, out->stored, out->duplicate ? 200 : 201);
}

// A dry run reads the motion (and checks the robot) only: any other field, an episode field included, is
// refused rather than ignored, so that a 200 never says a field was checked when it was not.
Answer Pipeline::validate_episode(const nlohmann::json& request) const {
  using submit_steps::request_limits;
  static const std::set<std::string> kFields = {"robot", "motion", "motionCsv", "fps"};
  if (request.is_object()) {
    if (auto s = only_known_fields(request, kFields); !s) return answer_error(s.error());
  }
  auto robot = request.find("robot");
  if (robot != request.end() && (!robot->is_string() || *robot != impl_->deps.config.robot)) {
    return error_answer(400, "unknown_robot", "this gateway validates " + impl_->deps.config.robot, "robot");
  }
  auto motion = parse_motion_field(request, request_limits(*impl_));
  if (!motion) return answer_error(motion.error());
  validator::GateOptions options;
  options.keep_series = false;
  auto gate = impl_->deps.gate->run(*motion, options);
  if (!gate) return answer_error(make_error("gate_failed", gate.error().detail, "motion"));
  const auto& g = *gate;
  const auto physics = eip712::PhysicsMetrics::from_gate(g.survived, g.tracked_s, g.mpjpe_mm, g.foot_skate_cm_s,
                                                         g.residual_g_mean, g.assist_g_mean);
  return Answer{200,
                {{"episodeHash", g.episode_hash.hex()},
                 {"validatorId", g.validator_id.hex()},
                 {"band", validator::band_number(g.band)},
                 {"bandName", g.band_name},
                 {"reasons", g.reasons},
                 {"metrics", physics_json(physics)},
                 {"gate", validator::metrics_json(g)}},
                {}};
}

}  // namespace han::gateway
