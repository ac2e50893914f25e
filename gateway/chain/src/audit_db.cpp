// The auditor's input from a registry database: its own integrity check first, then every leaf and the
// attestation stored for it.
#include "audit_input.h"
#include "han/registry/integrity.h"
#include "han/registry/registry.h"

namespace han::chain {

Result<AuditInput> read_audit_db(const std::string& path, const Progress& progress) {
  auto integrity = registry::check_integrity(path);
  if (!integrity) return integrity.error();
  auto reg = registry::Registry::open_read_only(path);
  if (!reg) return reg.error();
  AuditInput in;
  in.domain = (*reg)->config().domain;
  for (const auto& f : integrity->failures) in.findings.push_back({"integrity", "database", f});
  auto size = (*reg)->log_size();
  if (!size) return size.error();
  auto cps = (*reg)->checkpoints();
  if (!cps) return cps.error();
  in.checkpoints = std::move(*cps);
  constexpr std::uint64_t kPage = 1000;
  for (std::uint64_t start = 0; start < *size; start += kPage) {
    auto digests = (*reg)->log_entries(start, std::min(kPage, *size - start));
    if (!digests) {  // a damaged log: the integrity check has named it; audit what could be read
      in.findings.push_back({"integrity", "entry " + std::to_string(start), digests.error().detail});
      break;
    }
    for (const auto& d : *digests) {
      AuditedEntry e;
      e.digest = d;
      auto stored = (*reg)->attestation_at(in.entries.size());
      if (!stored) return stored.error();
      if (*stored) {
        e.attestation = (*stored)->attestation;
        e.signatures = (*stored)->signatures;
      }
      in.entries.push_back(std::move(e));
      if (progress) progress(in.entries.size(), *size);
    }
  }
  return in;
}

}  // namespace han::chain
