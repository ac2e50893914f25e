#include "han/registry/quorum.h"

#include <algorithm>

namespace han::registry {

namespace {
bool contains(const std::vector<Address>& list, const Address& a) {
  return std::find(list.begin(), list.end(), a) != list.end();
}
}  // namespace

std::string_view signer_status_name(SignerStatus s) {
  switch (s) {
    case SignerStatus::ok: return "ok";
    case SignerStatus::bad_signature: return "bad_signature";
    case SignerStatus::not_oracle: return "signer_not_oracle";
    case SignerStatus::duplicate: return "duplicate_signer";
  }
  return "bad_signature";
}

QuorumCheck check_quorum(const Bytes32& digest, const std::vector<Signature>& signatures, const OracleSet& set) {
  QuorumCheck out;
  out.quorum = set.quorum;
  for (const auto& sig : signatures) {
    SignerCheck c;
    auto signer = recover_signer(digest, sig);
    if (!signer) {
      c.detail = signer.error().detail;
    } else if (c.signer = *signer; !contains(set.members, *signer)) {
      c.status = SignerStatus::not_oracle;
      c.detail = "signed by " + signer->checksummed() + ", not in the oracle set";
    } else if (contains(out.signers, *signer)) {
      c.status = SignerStatus::duplicate;
      c.detail = signer->checksummed() + " signed twice";
    } else {
      c.status = SignerStatus::ok;
      out.signers.push_back(*signer);
    }
    out.each.push_back(std::move(c));
  }
  return out;
}

Status require_quorum(const Bytes32& digest, const std::vector<Signature>& signatures, const OracleSet& set) {
  const QuorumCheck q = check_quorum(digest, signatures, set);
  for (std::size_t i = 0; i < q.each.size(); ++i) {
    if (q.each[i].status != SignerStatus::ok)
      return make_error(std::string(signer_status_name(q.each[i].status)), q.each[i].detail,
                        "signatures[" + std::to_string(i) + "]");
  }
  if (!q.met())
    return make_error("quorum_not_met", std::to_string(q.signers.size()) + " distinct oracle signers, " +
                                            std::to_string(q.quorum) + " required", "signatures");
  return ok_status();
}

Status check_oracle_set(const OracleSet& set) {
  for (std::size_t i = 0; i < set.members.size(); ++i) {
    if (set.members[i].is_zero()) return make_error("invalid_oracle_set", "an oracle address is zero", "oracles");
    for (std::size_t j = 0; j < i; ++j) {
      if (set.members[i] == set.members[j])
        return make_error("invalid_oracle_set", set.members[i].checksummed() + " is listed twice", "oracles");
    }
  }
  if (set.quorum < 1 || set.quorum > set.members.size())
    return make_error("invalid_oracle_set", "the quorum must be between 1 and the number of oracles", "quorum");
  return ok_status();
}

}  // namespace han::registry
