#include "han/eip712/transaction.h"

#include "han/eip712/hash.h"
#include "han/eip712/rlp.h"

namespace han::tx {
namespace {

using rlp::Item;

constexpr std::uint8_t kType = 0x02;

std::vector<Item> unsigned_fields(const Eip1559Transaction& t) {
  std::vector<Item> access;
  for (const auto& e : t.access_list) {
    std::vector<Item> keys;
    for (const auto& k : e.storage_keys) keys.push_back(Item::bytes_of(k.view()));
    access.push_back(Item::list({Item::bytes_of(e.address.view()), Item::list(std::move(keys))}));
  }
  return {Item::uint(t.chain_id),        Item::uint(t.nonce),     Item::uint(t.max_priority_fee_per_gas),
          Item::uint(t.max_fee_per_gas), Item::uint(t.gas_limit), t.to ? Item::bytes_of(t.to->view()) : Item::bytes({}),
          Item::uint(t.value),           Item::bytes(t.data),     Item::list(std::move(access))};
}

Bytes typed(const std::vector<Item>& fields) {
  Bytes out{kType};
  append(out, rlp::encode(Item::list(fields)));
  return out;
}

Error bad(const std::string& detail, const std::string& field) {
  return make_error("invalid_transaction", detail, field);
}

Result<std::uint64_t> u64(const Item& item, const std::string& field) {
  auto v = rlp::to_uint(item, field);
  if (!v) return v.error();
  if (*v > std::numeric_limits<std::uint64_t>::max()) return bad("does not fit in 64 bits", field);
  return static_cast<std::uint64_t>(*v);
}

Result<Bytes32> word(const Item& item, const std::string& field) {
  auto v = rlp::to_uint(item, field);
  if (!v) return v.error();
  return to_be32(*v);
}

Result<std::vector<AccessListEntry>> access_list_of(const Item& item) {
  if (!item.is_list()) return bad("access list must be a list", "accessList");
  std::vector<AccessListEntry> out;
  for (const auto& e : item.as_list()) {
    if (!e.is_list() || e.as_list().size() != 2 || e.as_list()[0].is_list() || e.as_list()[0].as_bytes().size() != 20 ||
        !e.as_list()[1].is_list())
      return bad("access list entry must be [address, [keys]]", "accessList");
    AccessListEntry entry{Address::from_span(e.as_list()[0].as_bytes()), {}};
    for (const auto& k : e.as_list()[1].as_list()) {
      if (k.is_list() || k.as_bytes().size() != 32) return bad("storage key must be 32 bytes", "accessList");
      entry.storage_keys.push_back(Bytes32::from_span(k.as_bytes()));
    }
    out.push_back(std::move(entry));
  }
  return out;
}

// Reads the nine unsigned fields; errors name the field.
Result<Eip1559Transaction> fields_of(const std::vector<Item>& f) {
  Eip1559Transaction t;
  auto chain = rlp::to_uint(f[0], "chainId");
  auto nonce = u64(f[1], "nonce");
  auto tip = rlp::to_uint(f[2], "maxPriorityFeePerGas");
  auto cap = rlp::to_uint(f[3], "maxFeePerGas");
  auto gas = u64(f[4], "gasLimit");
  auto value = rlp::to_uint(f[6], "value");
  if (!chain) return chain.error();
  if (!nonce) return nonce.error();
  if (!tip) return tip.error();
  if (!cap) return cap.error();
  if (!gas) return gas.error();
  if (!value) return value.error();
  if (f[5].is_list() || (f[5].as_bytes().size() != 0 && f[5].as_bytes().size() != 20))
    return bad("to must be empty or 20 bytes", "to");
  if (f[7].is_list()) return bad("data must be a byte string", "data");
  auto access = access_list_of(f[8]);
  if (!access) return access.error();
  t.chain_id = *chain;
  t.nonce = *nonce;
  t.max_priority_fee_per_gas = *tip;
  t.max_fee_per_gas = *cap;
  t.gas_limit = *gas;
  if (!f[5].as_bytes().empty()) t.to = Address::from_span(f[5].as_bytes());
  t.value = *value;
  t.data = f[7].as_bytes();
  t.access_list = std::move(*access);
  return t;
}

}  // namespace

Bytes Eip1559Transaction::unsigned_payload() const { return typed(unsigned_fields(*this)); }

Bytes32 Eip1559Transaction::signing_hash() const { return keccak256(unsigned_payload()); }

Bytes SignedTransaction::raw() const {
  auto fields = unsigned_fields(tx);
  fields.push_back(Item::uint(y_parity));
  fields.push_back(Item::uint(from_be(r.view())));
  fields.push_back(Item::uint(from_be(s.view())));
  return typed(fields);
}

Bytes32 SignedTransaction::hash() const { return keccak256(raw()); }

Result<Address> SignedTransaction::sender() const {
  if (y_parity > 1) return make_error("invalid_signature", "yParity must be 0 or 1");
  Signature sig;
  std::copy(r.bytes.begin(), r.bytes.end(), sig.bytes.begin());
  std::copy(s.bytes.begin(), s.bytes.end(), sig.bytes.begin() + 32);
  sig.bytes[64] = static_cast<std::uint8_t>(27 + y_parity);
  return recover_signer(tx.signing_hash(), sig);
}

SignedTransaction sign(const Eip1559Transaction& tx, const PrivateKey& key) {
  Signature sig = sign_digest(key, tx.signing_hash());
  SignedTransaction out{tx, static_cast<std::uint8_t>(sig.bytes[64] - 27), {}, {}};
  std::copy_n(sig.bytes.begin(), 32, out.r.bytes.begin());
  std::copy_n(sig.bytes.begin() + 32, 32, out.s.bytes.begin());
  return out;
}

Result<SignedTransaction> decode_signed(ByteView raw) {
  if (raw.empty() || raw[0] != kType) return bad("not a type-2 (EIP-1559) transaction", "type");
  auto item = rlp::decode(raw.subspan(1));
  if (!item) return item.error();
  if (!item->is_list() || item->as_list().size() != 12) return bad("expected 12 fields", "");
  const auto& f = item->as_list();
  auto t = fields_of(f);
  if (!t) return t.error();
  auto parity = u64(f[9], "yParity");
  auto r = word(f[10], "r");
  auto s = word(f[11], "s");
  if (!parity) return parity.error();
  if (*parity > 1) return bad("yParity must be 0 or 1", "yParity");
  if (!r) return r.error();
  if (!s) return s.error();
  return SignedTransaction{std::move(*t), static_cast<std::uint8_t>(*parity), *r, *s};
}

}  // namespace han::tx
