// Values the registry stores and returns: episodes, attestations, checkpoints, ledger entries.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "han/eip712/oracle_types.h"
#include "han/eip712/secp256k1.h"
#include "han/eip712/uint256.h"
#include "han/registry/config.h"

namespace han::registry {

/// The white paper's Table 4 episode fields that the gateway knows at submission.
struct EpisodeMeta {
  std::string source;
  std::string task;  ///< canonical task name
  std::string embodiment;
  std::string robot_name;
  std::int64_t num_frames = 0;
  std::string task_description;
  std::string scene;
  std::string objects_json = "[]";
  std::string processed_path;
  std::string processing_error;
  std::string mp4_path;
  Bytes submission_sig;  ///< the device's EpisodeSubmission signature σ_i
  Address device;
  std::uint64_t captured_at = 0;
};

/// The physics gate's raw outputs (s, d, μ, φ, residual, assist) as the validator computed them.
struct GateMetrics {
  bool survived = false;
  double tracked_s = 0;
  double mpjpe_mm = 0;
  double foot_skate_cm_s = 0;
  double residual_fraction = 0;
  double assist_fraction = 0;
};

/// Eq. 1 factors besides Q: W = Q · w(task) · α(Δ) · m(band).
struct WeightFactors {
  double task_weight = 1;
  double diversity_multiplier = 1;
  double band_multiplier = 1;
};

/// Everything accept_episode records (SPEC §2 steps 8–10), with the attestation already signed.
struct AcceptRequest {
  eip712::MotionAttestation attestation;
  std::vector<Signature> signatures;  ///< one, or m of n in quorum mode
  EpisodeMeta meta;
  GateMetrics metrics;
  double quality = 0;                 ///< Q of Eq. 6
  std::optional<double> novelty;      ///< N of Eq. 4–5, when an embedding was given
  bool near_duplicate = false;
  WeightFactors weight;
  std::vector<std::string> flags;     ///< reasons worth keeping (e.g. submitted physics differed)
  std::vector<float> embedding;       ///< joins the task's novelty corpus (meta.task) when non-empty
};

struct StoredAttestation {
  eip712::MotionAttestation attestation;
  Bytes32 digest;
  std::vector<Signature> signatures;
  std::uint64_t log_index = 0;
};

struct AcceptOutcome {
  StoredAttestation stored;
  bool duplicate = false;      ///< the episodeHash was already accepted; nothing new was recorded
  bool over_capacity = false;  ///< attested, but eligibility weight 0 (reason over_capacity)
  double weight = 0;           ///< W recorded for eligibility
};

/// A rejected episode (band 0 or a failed check): recorded with its reasons, nothing else.
struct RejectRequest {
  Bytes32 episode_hash;
  Bytes32 validator_id;  ///< one rejection record per (episode_hash, validator_id); a repeat is a no-op
  Address contributor;
  EpisodeMeta meta;
  std::optional<GateMetrics> metrics;
  double quality = 0;
  std::optional<double> novelty;
  std::uint8_t band = 0;
  std::vector<std::string> reasons;
  std::uint64_t recorded_at = 0;
};

struct StoredCheckpoint {
  eip712::LogCheckpoint checkpoint;
  Bytes32 digest;
  std::vector<Signature> signatures;
};

/// A page of the stored checkpoints, oldest first, and how many are stored in all.
struct CheckpointPage {
  std::uint64_t total = 0;
  std::vector<StoredCheckpoint> checkpoints;
};

/// What a signature was made for; one digest per (kind, subject), ever.
enum class SigningKind : std::uint8_t { attestation, checkpoint };

/// A (kind, subject) → digest reservation in the signing record, made before any key is used.
struct SigningReservation {
  Bytes32 digest;
  std::uint64_t timestamp = 0;        ///< the signed message's timestamp: a retry rebuilds the same digest
  std::vector<Signature> signatures;  ///< empty until the signatures were recorded
  /// What the caller kept with the reservation to rebuild the same signed message on a retry (the
  /// gateway: the attestation and the inputs it was derived from); empty for checkpoints and for
  /// reservations made before schema 4.
  std::string message;
  bool fresh = false;                 ///< this call made the reservation
};

/// One stored embedding of an accepted episode (the novelty corpus, SPEC §2 step 4).
struct StoredEmbedding {
  Bytes32 episode_hash;
  std::string task;
  std::vector<float> vector;
};

struct VeLock {
  uint256 amount = 0;
  std::uint64_t unlock_time = 0;  ///< rounded down to a week
};

/// One indexer-mirrored chain event for the veHAN vault.
struct VeEvent {
  enum class Op : std::uint8_t { create, increase_amount, extend, withdraw };
  std::string event_id;  ///< the chain event's id (e.g. txhash:logIndex); a replay is a no-op
  Op op = Op::create;
  Address owner;
  uint256 amount = 0;            ///< create, increase_amount
  std::uint64_t unlock_time = 0; ///< create, extend (rounded down to a week here)
  std::uint64_t at = 0;          ///< block timestamp
};

struct CreditPurchase {
  std::string event_id;
  Address buyer;
  uint256 han_amount = 0;  ///< must be a whole number of credits at the configured price
  std::uint64_t at = 0;
};

struct PurchaseReceipt {
  std::uint64_t credits = 0;
  std::uint64_t epoch = 0;
  std::array<uint256, kPoolCount> routed{};
  bool replay = false;
};

struct CapacityState {
  std::uint64_t epoch = 0;
  std::uint64_t base = 0;
  std::uint64_t credits = 0;
  std::uint64_t used = 0;
};

struct ContributorTotals {
  std::uint64_t credits_bought = 0;
  uint256 han_spent = 0;
  uint256 han_burned = 0;
  uint256 han_sunk = 0;
};

/// SPEC §6.3: one eligibility record per accepted episode. Future reward weight only, never claimable.
struct EligibilityRecord {
  Bytes32 episode_hash;
  Address contributor;
  std::uint64_t epoch = 0;
  double quality = 0;
  std::uint8_t band = 0;
  eip712::PhysicsMetrics physics;
  std::optional<double> novelty;
  bool near_duplicate = false;
  uint256 ve_power = 0;
  std::uint64_t lock_remaining_s = 0;
  std::uint64_t days_since_tge = 0;
  std::uint64_t credits_bought = 0;
  uint256 han_burned_or_sunk = 0;
  bool over_capacity = false;
  double weight = 0;
  std::uint64_t recorded_at = 0;
};

enum class Role : std::uint8_t { ingest, indexer, auditor, admin };
std::string_view role_name(Role r);

}  // namespace han::registry
