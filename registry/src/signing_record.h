// Internal: the persistent signing record (SPEC §3.3), written in the caller's transaction.
//
// A row is made as a reservation (empty signatures) before any key is used; the signatures are filled in
// when the signed record is stored. One digest per (kind, subject), ever.
#pragma once

#include <optional>
#include <vector>

#include "han/registry/records.h"
#include "db.h"

namespace han::registry::signing {

std::string_view kind_name(SigningKind kind);
/// Subject of a checkpoint signature: the tree size as 8 big-endian bytes.
Bytes checkpoint_subject(std::uint64_t tree_size);

std::optional<SigningReservation> find(sql::Db& db, SigningKind kind, ByteView subject);
/// In one step: the reservation for (kind, subject) if there is one (whatever its digest), else a new one
/// of `digest`, `timestamp` and `message` (fresh = true).
Result<SigningReservation> find_or_reserve(sql::Db& db, SigningKind kind, ByteView subject, const Bytes32& digest,
                                           std::uint64_t timestamp, const std::string& message);
/// Reserves (kind, subject, digest) or returns the same reservation again; a different digest is
/// `signing_conflict`.
Result<SigningReservation> reserve(sql::Db& db, SigningKind kind, ByteView subject, const Bytes32& digest,
                                   std::uint64_t timestamp);
/// Fills in the signatures of a reservation holding `digest` (or returns those already recorded);
/// no reservation is `not_reserved`, another digest `signing_conflict`.
Result<std::vector<Signature>> record(sql::Db& db, SigningKind kind, ByteView subject, const Bytes32& digest,
                                      const std::vector<Signature>& signatures);

}  // namespace han::registry::signing
