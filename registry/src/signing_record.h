// Internal: the persistent signing record (SPEC §3.3), written in the caller's transaction.
#pragma once

#include <vector>

#include "han/registry/records.h"
#include "sqlite.h"

namespace han::registry::signing {

std::string_view kind_name(SigningKind kind);
/// Subject of a checkpoint signature: the tree size as 8 big-endian bytes.
Bytes checkpoint_subject(std::uint64_t tree_size);

/// Records (kind, subject, digest, signatures) or returns what is stored for the same digest;
/// a different digest for the subject is `signing_conflict`.
Result<std::vector<Signature>> record(sql::Db& db, SigningKind kind, ByteView subject, const Bytes32& digest,
                                      const std::vector<Signature>& signatures, std::uint64_t now);

}  // namespace han::registry::signing
