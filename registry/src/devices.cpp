// Registry: device bindings (one device, one contributor; the contributor signs the DeviceBinding).
#include <algorithm>

#include "registry_impl.h"

namespace han::registry {

Status check_binding_signature(const eip712::DeviceBinding& b, const Signature& signature,
                               const eip712::Domain& domain) {
  auto signer = recover_signer(eip712::digest(b, domain), signature);
  if (!signer) return make_error("invalid_binding_signature", signer.error().detail, "signature");
  if (*signer != b.contributor) {
    return make_error("invalid_binding_signature", "binding is not signed by the contributor", "signature");
  }
  return ok_status();
}

Status Registry::bind_device(const eip712::DeviceBinding& b, const Signature& signature) {
  if (b.device.is_zero()) return make_error("invalid_device", "device address is zero", "device");
  if (b.contributor.is_zero()) return make_error("invalid_contributor", "contributor is zero", "contributor");
  if (auto s = check_binding_signature(b, signature, impl_->config.domain); !s) return s;
  return impl_->write([&](sql::Db& db) -> Status {
    auto& st = db.q("SELECT contributor, bound_at, signature FROM devices WHERE device = ?1", b.device);
    if (st.step()) {
      // Only the very same binding again (a retried request) is accepted; anything else is a rebinding.
      const bool same = st.addr(0) == b.contributor && st.u64(1) == b.bound_at &&
                        st.blob(2) == Bytes(signature.bytes.begin(), signature.bytes.end());
      st.reset();
      if (same) return ok_status();
      return make_error("device_already_bound", "a device is bound to one contributor, once", "device");
    }
    db.q("INSERT INTO devices(device, contributor, bound_at, signature) VALUES(?1, ?2, ?3, ?4)", b.device,
         b.contributor, b.bound_at, ByteView(signature.bytes))
        .run();
    return ok_status();
  });
}

Result<std::optional<Address>> Registry::device_contributor(const Address& device) const {
  return impl_->read([&](sql::Db& db) -> Result<std::optional<Address>> {
    auto& st = db.q("SELECT contributor FROM devices WHERE device = ?1", device);
    if (!st.step()) return std::optional<Address>();
    return std::optional<Address>(st.addr(0));
  });
}

Result<std::optional<Registry::StoredBinding>> Registry::device_binding(const Address& device) const {
  return impl_->read([&](sql::Db& db) -> Result<std::optional<StoredBinding>> {
    auto& st = db.q("SELECT contributor, bound_at, signature FROM devices WHERE device = ?1", device);
    if (!st.step()) return std::optional<StoredBinding>();
    StoredBinding out{{device, st.addr(0), st.u64(1)}, {}};
    const Bytes sig = st.blob(2);
    if (sig.size() != out.signature.bytes.size()) return make_error("db_corrupt", "a device binding's signature is not 65 bytes", "devices");
    std::copy(sig.begin(), sig.end(), out.signature.bytes.begin());
    return std::optional<StoredBinding>(out);
  });
}

}  // namespace han::registry
