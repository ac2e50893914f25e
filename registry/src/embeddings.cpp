#include "embeddings.h"

#include <bit>
#include <cstring>

#include "registry_impl.h"

namespace han::registry {

namespace embeddings {

static_assert(std::endian::native == std::endian::little, "embeddings are stored as little-endian float32");

void insert(sql::Db& db, const Bytes32& episode_hash, const std::string& task, const std::vector<float>& vector) {
  Bytes raw(vector.size() * sizeof(float));
  std::memcpy(raw.data(), vector.data(), raw.size());
  db.q("INSERT INTO embeddings(episode_hash, task, dim, vector) VALUES(?1, ?2, ?3, ?4)", episode_hash, task,
       static_cast<std::uint64_t>(vector.size()), raw)
      .run();
}

void for_each(sql::Db& db, const std::function<void(const StoredEmbedding&)>& visit) {
  auto& st = db.q("SELECT episode_hash, task, dim, vector FROM embeddings ORDER BY task, episode_hash");
  StoredEmbedding e;
  while (st.step()) {
    e.episode_hash = st.b32(0);
    e.task = st.text(1);
    const Bytes raw = st.blob(3);
    if (raw.size() != st.u64(2) * sizeof(float)) {
      throw sql::DbFailure{make_error("db_corrupt", "stored embedding has the wrong length")};
    }
    e.vector.resize(raw.size() / sizeof(float));
    std::memcpy(e.vector.data(), raw.data(), raw.size());
    visit(e);
  }
}

}  // namespace embeddings

Status Registry::for_each_embedding(const std::function<void(const StoredEmbedding&)>& visit) const {
  return impl_->read([&](sql::Db& db) -> Status {
    embeddings::for_each(db, visit);
    return ok_status();
  });
}

}  // namespace han::registry
