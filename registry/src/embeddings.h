// Internal: the novelty corpus (SPEC §2 step 4): accepted episodes' embeddings, float32 little-endian.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "han/registry/records.h"
#include "db.h"

namespace han::registry::embeddings {

void insert(sql::Db& db, const Bytes32& episode_hash, const std::string& task, const std::vector<float>& vector);
void for_each(sql::Db& db, const std::function<void(const StoredEmbedding&)>& visit);

}  // namespace han::registry::embeddings
