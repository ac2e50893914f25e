// Registry: the checkpoint publisher's state (issue 8). Every row is written before the transaction it
// describes leaves the process, so a restart finds each attempt and never signs a second nonce.
#include "codec.h"
#include "registry_impl.h"

namespace han::registry {

namespace {

constexpr std::string_view kStatusNames[] = {"pending", "mined", "confirmed", "reverted"};

PublicationStatus status_of(std::string_view name) {
  for (std::size_t i = 0; i < std::size(kStatusNames); ++i) {
    if (kStatusNames[i] == name) return static_cast<PublicationStatus>(i);
  }
  throw sql::DbFailure{make_error("db_corrupt", "unknown publication status")};
}

void insert_attempt(sql::Db& db, std::uint64_t tree_size, const PublicationAttempt& a) {
  db.q("INSERT INTO publication_attempts(tx_hash, tree_size, raw, max_fee, priority_fee, created_at) "
       "VALUES(?1, ?2, ?3, ?4, ?5, ?6)",
       a.tx_hash, tree_size, a.raw, to_decimal(a.max_fee), to_decimal(a.priority_fee), a.created_at)
      .run();
}

std::vector<PublicationAttempt> attempts_of(sql::Db& db, std::uint64_t tree_size) {
  std::vector<PublicationAttempt> out;
  auto& st = db.q("SELECT tx_hash, raw, max_fee, priority_fee, created_at FROM publication_attempts "
                  "WHERE tree_size = ?1 ORDER BY id",
                  tree_size);
  while (st.step()) out.push_back({st.b32(0), st.blob(1), u256_col(st, 2), u256_col(st, 3), st.u64(4)});
  return out;
}

constexpr const char* kSelect =
    "SELECT tree_size, digest, sender, nonce, status, tx_hash, block_number FROM publications ";

std::vector<Publication> rows(sql::Db& db, sql::Stmt& st) {
  std::vector<Publication> out;
  while (st.step()) {
    Publication p;
    p.tree_size = st.u64(0);
    p.digest = st.b32(1);
    p.sender = st.addr(2);
    p.nonce = st.u64(3);
    p.status = status_of(st.text(4));
    if (!st.is_null(5)) p.tx_hash = st.b32(5);
    if (!st.is_null(6)) p.block_number = st.u64(6);
    out.push_back(std::move(p));
  }
  for (auto& p : out) p.attempts = attempts_of(db, p.tree_size);
  return out;
}

}  // namespace

std::string_view publication_status_name(PublicationStatus s) { return kStatusNames[static_cast<std::size_t>(s)]; }

Status Registry::begin_publication(const Publication& p) {
  if (p.attempts.size() != 1) return make_error("invalid_publication", "a new publication has one attempt", "attempts");
  return impl_->write([&](sql::Db& db) -> Status {
    auto& exists = db.q("SELECT 1 FROM publications WHERE tree_size = ?1", p.tree_size);
    const bool found = exists.step();
    exists.reset();
    if (found) return make_error("publication_exists", "tree size already being published", "tree_size");
    const std::uint64_t at = p.attempts.front().created_at;
    db.q("INSERT INTO publications(tree_size, digest, sender, nonce, status, created_at, updated_at) "
         "VALUES(?1, ?2, ?3, ?4, 'pending', ?5, ?5)",
         p.tree_size, p.digest, p.sender, p.nonce, at)
        .run();
    insert_attempt(db, p.tree_size, p.attempts.front());
    db.q("INSERT INTO sender_nonces(sender, next_nonce) VALUES(?1, ?2) "
         "ON CONFLICT(sender) DO UPDATE SET next_nonce = "
         "CASE WHEN sender_nonces.next_nonce > ?2 THEN sender_nonces.next_nonce ELSE ?2 END",
         p.sender, p.nonce + 1)
        .run();
    return ok_status();
  });
}

Status Registry::add_publication_attempt(std::uint64_t tree_size, const PublicationAttempt& attempt) {
  return impl_->write([&](sql::Db& db) -> Status {
    auto& exists = db.q("SELECT 1 FROM publications WHERE tree_size = ?1", tree_size);
    const bool found = exists.step();
    exists.reset();
    if (!found) return make_error("unknown_publication", "no publication for this tree size", "tree_size");
    insert_attempt(db, tree_size, attempt);
    return ok_status();
  });
}

Status Registry::set_publication_status(std::uint64_t tree_size, PublicationStatus status,
                                        std::optional<Bytes32> tx_hash, std::optional<std::uint64_t> block_number,
                                        std::uint64_t at) {
  return impl_->write([&](sql::Db& db) -> Status {
    db.q("UPDATE publications SET status = ?2, tx_hash = ?3, block_number = ?4, updated_at = ?5 WHERE tree_size = ?1",
         tree_size, publication_status_name(status), tx_hash, block_number, at)
        .run();
    if (db.changes() != 1) return make_error("unknown_publication", "no publication for this tree size", "tree_size");
    return ok_status();
  });
}

Result<std::optional<Publication>> Registry::publication(std::uint64_t tree_size) const {
  return impl_->read([&](sql::Db& db) -> Result<std::optional<Publication>> {
    static const std::string kOne = std::string(kSelect) + "WHERE tree_size = ?1";
    auto found = rows(db, db.q(kOne.c_str(), tree_size));
    if (found.empty()) return std::optional<Publication>();
    return std::optional<Publication>(std::move(found.front()));
  });
}

Result<std::vector<Publication>> Registry::unfinished_publications() const {
  return impl_->read([&](sql::Db& db) -> Result<std::vector<Publication>> {
    static const std::string kOpen =
        std::string(kSelect) + "WHERE status IN ('pending', 'mined') ORDER BY tree_size";
    return rows(db, db.q(kOpen.c_str()));
  });
}

Result<std::optional<std::uint64_t>> Registry::next_nonce(const Address& sender) const {
  return impl_->read([&](sql::Db& db) -> Result<std::optional<std::uint64_t>> {
    auto& st = db.q("SELECT next_nonce FROM sender_nonces WHERE sender = ?1", sender);
    if (!st.step()) return std::optional<std::uint64_t>();
    const std::uint64_t n = st.u64(0);
    st.reset();
    return std::optional<std::uint64_t>(n);
  });
}

Result<std::uint64_t> Registry::chain_cursor(std::string_view name) const {
  return impl_->read([&](sql::Db& db) -> Result<std::uint64_t> {
    auto& st = db.q("SELECT next_block FROM chain_cursors WHERE name = ?1", name);
    if (!st.step()) return std::uint64_t{0};
    const std::uint64_t n = st.u64(0);
    st.reset();
    return n;
  });
}

Status Registry::set_chain_cursor(std::string_view name, std::uint64_t next_block) {
  return impl_->write([&](sql::Db& db) -> Status {
    db.q("INSERT INTO chain_cursors(name, next_block) VALUES(?1, ?2) ON CONFLICT(name) DO UPDATE SET next_block = ?2",
         name, next_block)
        .run();
    return ok_status();
  });
}

}  // namespace han::registry
