// The Pipeline's set-up and its read endpoints (attestations, checkpoints); submit is pipeline_submit.cpp.
#include <chrono>

#include "han/gateway/log_json.h"
#include "cosign_client.h"
#include "pipeline_impl.h"

namespace han::gateway {

namespace {

std::uint64_t system_seconds() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

NoveltyIndexParams index_params(const QualityConfig& q) {
  NoveltyIndexParams p;
  p.m = q.ann_m;
  p.ef_construction = q.ann_ef_construction;
  p.ef_search = q.ann_ef_search;
  return p;
}

}  // namespace

Pipeline::Impl::Impl(PipelineDeps d) : deps(std::move(d)), novelty(index_params(deps.config.quality)) {
  if (!deps.clock) deps.clock = system_seconds;
}

Result<nlohmann::json> Pipeline::Impl::stored_body(const registry::StoredAttestation& s) const {
  auto proof = deps.registry->inclusion_proof(s.log_index, s.log_index + 1);
  if (!proof) return proof.error();
  auto root = deps.registry->log_root(s.log_index + 1);
  if (!root) return root.error();
  return attestation_json(s, domain(), inclusion_proof_json(*proof, *root));
}

Result<std::unique_ptr<Pipeline>> Pipeline::create(PipelineDeps deps) {
  if (!deps.registry || !deps.gate || !deps.signer) {
    return make_error("invalid_pipeline", "a pipeline needs a registry, a gate and a signer");
  }
  if (auto c = check_gateway_config(deps.config); !c) return c.error();
  if (deps.gate->robot().profile.name != deps.config.robot) {
    return make_error("config_invalid", "the gate's robot is not gate.robot", "gate.robot");
  }
  auto impl = std::make_unique<Impl>(std::move(deps));
  if (!impl->deps.cosign_log_path.empty()) {
    auto log = CosignLog::open(impl->deps.cosign_log_path);
    if (!log) return log.error();
    impl->cosign_log = std::move(*log);
  }
  // The novelty corpus lives in the registry; the index is rebuilt from it on every start.
  Status failed = ok_status();
  auto visited = impl->deps.registry->for_each_embedding([&](const registry::StoredEmbedding& e) {
    if (failed) failed = impl->novelty.add(e.task, e.vector);
  });
  if (!visited) return visited.error();
  if (!failed) return failed.error();
  return std::unique_ptr<Pipeline>(new Pipeline(std::move(impl)));
}

Pipeline::Pipeline(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Pipeline::~Pipeline() = default;

const registry::Registry& Pipeline::registry() const { return *impl_->deps.registry; }
const validator::Gate& Pipeline::gate() const { return *impl_->deps.gate; }
const GatewayConfig& Pipeline::config() const { return impl_->deps.config; }
const OracleSigner& Pipeline::signer() const { return *impl_->deps.signer; }

Answer Pipeline::attestation(std::string_view episode_hash_hex) const {
  auto hash = Bytes32::from_hex(episode_hash_hex);
  if (!hash) return error_answer(400, "invalid_field", "episodeHash must be 0x + 32 bytes of hex", "episodeHash");
  auto found = impl_->deps.registry->find_attestation(*hash);
  if (!found) return answer_error(found.error());
  if (!*found) return error_answer(404, "not_found", "no attestation for this episodeHash", "episodeHash");
  const auto& s = **found;
  // Proof against the newest checkpoint when it covers the leaf, else against the tree right after it.
  auto latest = impl_->deps.registry->latest_checkpoint();
  if (!latest) return answer_error(latest.error());
  const bool covered = *latest && (*latest)->checkpoint.tree_size > s.log_index;
  const std::uint64_t size = covered ? (*latest)->checkpoint.tree_size : s.log_index + 1;
  auto proof = impl_->deps.registry->inclusion_proof(s.log_index, size);
  if (!proof) return answer_error(proof.error());
  auto root = impl_->deps.registry->log_root(size);
  if (!root) return answer_error(root.error());
  nlohmann::json body = attestation_json(s, impl_->domain(), inclusion_proof_json(*proof, *root));
  if (covered) body["checkpoint"] = checkpoint_json(**latest, impl_->domain());
  return Answer{200, std::move(body), {}};
}

Answer Pipeline::latest_checkpoint() const {
  auto latest = impl_->deps.registry->latest_checkpoint();
  if (!latest) return answer_error(latest.error());
  if (!*latest) return error_answer(404, "not_found", "no checkpoint has been signed yet");
  return Answer{200, checkpoint_json(**latest, impl_->domain()), {}};
}

bool Pipeline::is_cosigner() const { return impl_->cosign_log != nullptr; }

Answer Pipeline::make_checkpoint() const {
  const Impl& p = *impl_;
  if (is_cosigner()) return error_answer(409, "cosigner_mode", "a co-signer signs only the leader's checkpoints");
  auto made = p.deps.registry->make_checkpoint(
      p.now(), registry::CheckpointSigner([&p](const registry::StoredCheckpoint& c) -> Result<std::vector<Signature>> {
        if (!p.deps.cosigners) return p.deps.signer->sign(c.digest);
        return p.deps.cosigners->complete(p.deps.cosigners->checkpoint(c, p.domain(), *p.deps.registry),
                                          *p.deps.signer, c.digest);
      }));
  if (!made) return answer_error(made.error());
  return Answer{200, checkpoint_json(*made, impl_->domain()), {}};
}

}  // namespace han::gateway
