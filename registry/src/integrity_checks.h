// Internal: the parts of check_integrity (integrity.cpp), each adding failures to the report.
#pragma once

#include <map>
#include <string>

#include "han/eip712/oracle_types.h"
#include "han/registry/integrity.h"
#include "db.h"

namespace han::registry::integrity {

/// Collects failures, keeping at most a few per check so a broken file still gives a readable report.
class Findings {
 public:
  explicit Findings(IntegrityReport& report) : report_(report) {}
  void fail(const std::string& check, const std::string& what);

 private:
  IntegrityReport& report_;
  std::map<std::string, int> counts_;
};

void check_storage(sql::Db& db, Findings& f);
/// Recomputes the tree from the leaves; returns the recomputed root at each checkpointed size.
std::map<std::uint64_t, Bytes32> check_log(sql::Db& db, Findings& f, std::uint64_t& size);
void check_checkpoints(sql::Db& db, const eip712::Domain& domain, const std::map<std::uint64_t, Bytes32>& roots,
                       Findings& f);
void check_attestations(sql::Db& db, const eip712::Domain& domain, Findings& f);
void check_acked(sql::Db& db, const std::vector<AckedAppend>& acked, Findings& f);
void check_vehan(sql::Db& db, Findings& f);
void check_credits(sql::Db& db, Findings& f);

}  // namespace han::registry::integrity
