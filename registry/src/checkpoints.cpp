// Registry: signed LogCheckpoints. One checkpoint per tree size, ever (the signing record enforces it).
#include <algorithm>

#include "codec.h"
#include "log_store.h"
#include "registry_impl.h"
#include "signing_record.h"

namespace han::registry {

namespace {
constexpr const char* kSelect = "SELECT tree_size, root_hash, timestamp, digest, signatures FROM checkpoints ";

StoredCheckpoint checkpoint_row(const sql::Stmt& st) {
  StoredCheckpoint c;
  c.checkpoint.tree_size = st.u64(0);
  c.checkpoint.root_hash = st.b32(1);
  c.checkpoint.timestamp = st.u64(2);
  c.digest = st.b32(3);
  c.signatures = signatures_col(st, 4);
  return c;
}

std::optional<StoredCheckpoint> one(sql::Stmt& st) {
  if (!st.step()) return std::nullopt;
  auto c = checkpoint_row(st);
  st.reset();
  return c;
}
}  // namespace

namespace {
// Step 1 (own transaction): the stored checkpoint of the current size, or the reservation of its digest.
// An earlier, interrupted attempt at this size left a reservation: its timestamp gives the same digest.
struct Prepared {
  StoredCheckpoint checkpoint;
  bool stored = false;
};
}  // namespace

Result<StoredCheckpoint> Registry::make_checkpoint(std::uint64_t timestamp, const Signer& sign) {
  return make_checkpoint(timestamp, CheckpointSigner([&sign](const StoredCheckpoint& c) { return sign(c.digest); }));
}

Result<StoredCheckpoint> Registry::make_checkpoint(std::uint64_t timestamp, const CheckpointSigner& sign) {
  auto prepared = impl_->write([&](sql::Db& db) -> Result<Prepared> {
    const std::uint64_t size = log_store::size(db);
    static const std::string kAtSize = std::string(kSelect) + "WHERE tree_size = ?1";
    if (auto existing = one(db.q(kAtSize.c_str(), size))) return Prepared{*existing, true};
    const Bytes subject = signing::checkpoint_subject(size);
    const auto earlier = signing::find(db, SigningKind::checkpoint, subject);
    Prepared p;
    p.checkpoint.checkpoint = {size, merkle::root(size, log_store::nodes(db)), earlier ? earlier->timestamp : timestamp};
    p.checkpoint.digest = eip712::digest(p.checkpoint.checkpoint, impl_->config.domain);
    auto reserved = signing::reserve(db, SigningKind::checkpoint, subject, p.checkpoint.digest,
                                     p.checkpoint.checkpoint.timestamp);
    if (!reserved) return reserved.error();
    p.checkpoint.signatures = reserved->signatures;
    return p;
  });
  if (!prepared) return prepared.error();
  if (prepared->stored) return prepared->checkpoint;
  StoredCheckpoint c = std::move(prepared->checkpoint);
  // Step 2: sign outside any transaction, only what the record allowed.
  if (c.signatures.empty()) {
    auto sigs = sign(c);
    if (!sigs) return sigs.error();
    c.signatures = std::move(*sigs);
  }
  // Step 3: store it, unless a concurrent call already did.
  return impl_->write([&](sql::Db& db) -> Result<StoredCheckpoint> {
    static const std::string kAtSize = std::string(kSelect) + "WHERE tree_size = ?1";
    const std::uint64_t size = c.checkpoint.tree_size;
    if (auto existing = one(db.q(kAtSize.c_str(), size))) return *existing;
    auto recorded = signing::record(db, SigningKind::checkpoint, signing::checkpoint_subject(size), c.digest,
                                    c.signatures);
    if (!recorded) return recorded.error();
    c.signatures = *recorded;
    db.q("INSERT INTO checkpoints(tree_size, root_hash, timestamp, digest, signatures) VALUES(?1, ?2, ?3, ?4, ?5)",
         size, c.checkpoint.root_hash, c.checkpoint.timestamp, c.digest, encode_signatures(c.signatures))
        .run();
    return c;
  });
}

Result<std::optional<StoredCheckpoint>> Registry::latest_checkpoint() const {
  return impl_->read([](sql::Db& db) -> Result<std::optional<StoredCheckpoint>> {
    static const std::string kLatest = std::string(kSelect) + "ORDER BY tree_size DESC LIMIT 1";
    return one(db.q(kLatest.c_str()));
  });
}

Result<std::optional<StoredCheckpoint>> Registry::checkpoint_at(std::uint64_t tree_size) const {
  return impl_->read([&](sql::Db& db) -> Result<std::optional<StoredCheckpoint>> {
    static const std::string kAtSize = std::string(kSelect) + "WHERE tree_size = ?1";
    return one(db.q(kAtSize.c_str(), tree_size));
  });
}

Result<std::vector<StoredCheckpoint>> Registry::checkpoints() const {
  return impl_->read([](sql::Db& db) -> Result<std::vector<StoredCheckpoint>> {
    static const std::string kAll = std::string(kSelect) + "ORDER BY tree_size";
    std::vector<StoredCheckpoint> out;
    auto& st = db.q(kAll.c_str());
    while (st.step()) out.push_back(checkpoint_row(st));
    return out;
  });
}

Result<CheckpointPage> Registry::checkpoints(std::uint64_t start, std::uint64_t count) const {
  return impl_->read([&](sql::Db& db) -> Result<CheckpointPage> {
    static const std::string kPage = std::string(kSelect) + "ORDER BY tree_size LIMIT ?2 OFFSET ?1";
    CheckpointPage page;
    auto& total = db.q("SELECT COUNT(*) FROM checkpoints");
    if (total.step()) page.total = total.u64(0);
    // Both bounds below the row count, so neither reaches SQL as a negative (unbounded) int64.
    if (start >= page.total || count == 0) return page;
    auto& st = db.q(kPage.c_str(), start, std::min(count, page.total - start));
    while (st.step()) page.checkpoints.push_back(checkpoint_row(st));
    return page;
  });
}

}  // namespace han::registry
