// The registry: one database holding episodes, attestations, the verifiable log, checkpoints, the signing
// record and the ledgers — a SQLite file (the embedded default) or, for a location `postgresql://…`, a
// PostgreSQL database shared by several instances (docs/postgres.md). Thread- and process-safe: one
// writer at a time across every process on the database, many concurrent readers.
//
// Every mutating call is one transaction that either applies fully or not at all. Busy beyond the
// bounded wait is the error `db_busy`, never a silent drop.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "han/registry/config.h"
#include "han/registry/publications.h"
#include "han/registry/records.h"

namespace han::registry {

/// Signs a digest with the oracle key(s); called only after the digest was reserved, outside any transaction.
using Signer = std::function<Result<std::vector<Signature>>(const Bytes32& digest)>;
/// The same for a checkpoint, shown the whole reserved checkpoint (tree size, root, timestamp, digest):
/// a quorum leader sends it to its co-signers.
using CheckpointSigner = std::function<Result<std::vector<Signature>>(const StoredCheckpoint& reserved)>;

struct InclusionProof {
  std::uint64_t index = 0;
  std::uint64_t tree_size = 0;
  Bytes32 leaf_hash;
  std::vector<Bytes32> proof;
};

/// Q, N and the Eq. 1 factors must be finite numbers (NaN would be NULL in SQLite's REAL NOT NULL and NaN in
/// PostgreSQL): `invalid_quality` (field quality), `invalid_novelty` (novelty), `invalid_weight_factor`
/// (weight.task_weight|diversity_multiplier|band_multiplier). accept_episode checks it; a caller about to
/// sign checks it first, so that nothing is signed that cannot be stored.
Status check_scores(double quality, const std::optional<double>& novelty, const WeightFactors& weight);

/// The contributor's signature over a DeviceBinding under `domain`: `invalid_binding_signature` (field
/// signature) unless it recovers to binding.contributor. bind_device checks it; a co-signer checks a
/// forwarded binding with it before trusting it.
Status check_binding_signature(const eip712::DeviceBinding& binding, const Signature& signature,
                               const eip712::Domain& domain);

/// The most entries one log_entries call returns (2 MiB of digests).
inline constexpr std::uint64_t kMaxLogEntries = 65536;

class Registry {
 public:
  /// Opens (creating and migrating as needed) the database at `path`. The domain and the ledger config
  /// are recorded on first open; a different one later is refused (`domain_mismatch`,
  /// `ledger_config_mismatch`, field naming the value).
  static Result<std::unique_ptr<Registry>> open(const std::string& path, const RegistryConfig& config,
                                                const OpenOptions& options = {});
  /// Opens an existing database for reading only, with the domain and ledger config it recorded.
  static Result<std::unique_ptr<Registry>> open_read_only(const std::string& path, const OpenOptions& options = {});
  ~Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  const RegistryConfig& config() const;

  /// Records the oracle signer addresses on first call; later calls (any instance, any process) must name
  /// the same ones, else `oracle_key_mismatch` (field `oracle.signers`): instances sharing one database
  /// sign with one key.
  Status pin_oracle_signers(const std::vector<Address>& signers);

  // --- Episodes (SPEC §2 steps 8–10) ---
  /// Re-checks the duplicate, then records capacity use, the attestation and its signing record, the log
  /// leaf, the eligibility record and the embedding in one transaction. A known episodeHash returns the
  /// stored attestation (duplicate = true) and records nothing. The digest must have been reserved
  /// (reserve_signing) first: anything else is `not_reserved`. Non-finite scores are refused before anything
  /// is written (check_scores).
  Result<AcceptOutcome> accept_episode(const AcceptRequest& request);
  /// Records a rejection once per (episodeHash, validatorId); the same again is a no-op.
  Status record_rejection(const RejectRequest& request);
  Result<std::optional<StoredAttestation>> find_attestation(const Bytes32& episode_hash) const;
  Result<std::optional<StoredAttestation>> attestation_at(std::uint64_t log_index) const;

  /// Every stored embedding, task by task (the novelty index is rebuilt from these on open).
  Status for_each_embedding(const std::function<void(const StoredEmbedding&)>& visit) const;

  // --- Signing record (SPEC §3.3) ---
  /// Reserves `digest` for (kind, subject) in its own transaction, before any key is used. A new
  /// reservation, or the same digest again, returns the reservation (with the signatures once recorded);
  /// a different digest is `signing_conflict` and nothing may be signed.
  Result<SigningReservation> reserve_signing(SigningKind kind, ByteView subject, const Bytes32& digest,
                                             std::uint64_t timestamp);
  /// One transaction, so instances sharing the database agree: the existing reservation for (kind,
  /// subject), whatever its digest (fresh = false), else a new one of `digest`, `timestamp` and `message`
  /// (fresh = true). The caller rebuilds its message from an existing one before anything is signed.
  Result<SigningReservation> find_or_reserve_signing(SigningKind kind, ByteView subject, const Bytes32& digest,
                                                     std::uint64_t timestamp, const std::string& message);
  /// The reservation for (kind, subject), if any (a retry reuses its timestamp).
  Result<std::optional<SigningReservation>> signing_reservation(SigningKind kind, ByteView subject) const;
  /// Records `digest` for (kind, subject) before the signatures may leave. The same digest again returns
  /// the stored signatures; a different digest for the same subject is `signing_conflict`.
  Result<std::vector<Signature>> record_signature(SigningKind kind, ByteView subject, const Bytes32& digest,
                                                  const std::vector<Signature>& signatures);

  // --- Verifiable log (SPEC §7) ---
  Result<std::uint64_t> log_size() const;
  /// Root at any size ≤ the current size.
  Result<Bytes32> log_root(std::optional<std::uint64_t> size = std::nullopt) const;
  Result<InclusionProof> inclusion_proof(std::uint64_t index, std::optional<std::uint64_t> size = std::nullopt) const;
  Result<std::vector<Bytes32>> consistency_proof(std::uint64_t from, std::uint64_t to) const;
  /// Leaf data (attestation digests) in [start, start + count), fewer past the end. At most kMaxLogEntries
  /// per call (`invalid_count`, field count, beyond it: page through a larger range).
  Result<std::vector<Bytes32>> log_entries(std::uint64_t start, std::uint64_t count) const;

  /// Signs and stores a LogCheckpoint of the current tree: reserves its digest first (own transaction),
  /// then signs outside any transaction, then stores it. If one exists for this size it is returned
  /// unchanged and `sign` is not called; a reservation left by an interrupted attempt is reused with its
  /// timestamp (same digest), so one size never gets two different checkpoints.
  Result<StoredCheckpoint> make_checkpoint(std::uint64_t timestamp, const Signer& sign);
  Result<StoredCheckpoint> make_checkpoint(std::uint64_t timestamp, const CheckpointSigner& sign);
  Result<std::optional<StoredCheckpoint>> latest_checkpoint() const;
  Result<std::optional<StoredCheckpoint>> checkpoint_at(std::uint64_t tree_size) const;
  Result<std::vector<StoredCheckpoint>> checkpoints() const;
  /// At most `count` checkpoints from the `start`-th oldest (0-based), read as one page: a public route
  /// serves these, and the table grows by one row per checkpoint for the life of the log.
  Result<CheckpointPage> checkpoints(std::uint64_t start, std::uint64_t count) const;

  // --- Devices (SPEC §2 step 3, §3) ---
  /// Binds binding.device to binding.contributor; `signature` must recover to the contributor over the
  /// DeviceBinding digest. One device, one contributor: any other binding of a bound device is refused.
  Status bind_device(const eip712::DeviceBinding& binding, const Signature& signature);
  Result<std::optional<Address>> device_contributor(const Address& device) const;
  /// The stored binding of `device` with the contributor's signature (a quorum leader forwards it to its
  /// co-signers, which verify it themselves: docs/chain.md).
  struct StoredBinding {
    eip712::DeviceBinding binding;
    Signature signature;
  };
  Result<std::optional<StoredBinding>> device_binding(const Address& device) const;

  // --- veHAN (SPEC §6.1) ---
  /// Applies one mirrored chain event; a replayed event id is a no-op (a different payload under a known
  /// id is `event_id_conflict`).
  Status apply_ve_event(const VeEvent& event);
  Result<VeLock> ve_lock(const Address& owner) const;
  /// amount · (unlock − t) / MAXTIME for the lock as it stood at time t (0 when none or expired).
  Result<uint256> ve_power(const Address& owner, std::uint64_t t) const;

  // --- Motion Credits (SPEC §6.2) ---
  Result<PurchaseReceipt> purchase_credits(const CreditPurchase& purchase);
  Result<CapacityState> capacity(const Address& contributor, std::uint64_t t) const;
  Result<ContributorTotals> contributor_totals(const Address& contributor) const;
  Result<std::array<uint256, kPoolCount>> pool_totals() const;
  std::uint64_t epoch_of(std::uint64_t t) const;

  // --- Eligibility (SPEC §6.3) ---
  Result<std::vector<EligibilityRecord>> eligibility(const Address& contributor) const;
  /// Always `claims_disabled` (see claims.h).
  Status claim(const Address& contributor) const;

  // --- API keys (SPEC §9), stored as SHA-256 hashes ---
  Status add_api_key(const std::string& key_id, Role role, std::string_view secret, std::uint64_t created_at);
  Status revoke_api_key(const std::string& key_id);
  /// The role of a presented key (constant-time compare), or `unauthorized`.
  Result<Role> authenticate(std::string_view secret) const;

  // --- On-chain publication of checkpoints and the chain indexer (issue 8; see publications.h) ---
  /// Records a new publication with its first attempt and sets the sender's next nonce past it, in one
  /// transaction, before anything is sent. `publication_exists` when the tree size already has one.
  Status begin_publication(const Publication& publication);
  /// Adds a replacement transaction (same nonce, higher fees) before it is sent.
  Status add_publication_attempt(std::uint64_t tree_size, const PublicationAttempt& attempt);
  /// Moves a publication to `status`, naming the mined attempt (`unknown_publication` if none).
  Status set_publication_status(std::uint64_t tree_size, PublicationStatus status, std::optional<Bytes32> tx_hash,
                                std::optional<std::uint64_t> block_number, std::uint64_t at);
  Result<std::optional<Publication>> publication(std::uint64_t tree_size) const;
  /// Every publication not yet confirmed or reverted, oldest tree size first.
  Result<std::vector<Publication>> unfinished_publications() const;
  /// The nonce the publisher uses next for `sender` (nullopt: never used).
  Result<std::optional<std::uint64_t>> next_nonce(const Address& sender) const;
  /// The first block the named chain reader has not read yet (0 when new).
  Result<std::uint64_t> chain_cursor(std::string_view name) const;
  Status set_chain_cursor(std::string_view name, std::uint64_t next_block);

  struct Impl;

 private:
  explicit Registry(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace han::registry
