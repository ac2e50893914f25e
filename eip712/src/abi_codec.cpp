#include <algorithm>

#include "han/eip712/abi.h"
#include "han/eip712/uint256.h"

namespace han::abi {
namespace {

using Kind = AbiType::Kind;
constexpr int kMaxDepth = 64;

Error mismatch(const std::string& detail, const std::string& path) {
  return make_error("abi_value_mismatch", detail, path);
}
Error bad_data(const std::string& detail, const std::string& path) {
  return make_error("invalid_abi_data", detail, path);
}

Bytes32 int_word(const Int& v) {
  Int m = v < 0 ? (Int(1) << 256) + v : v;
  return to_be32(static_cast<uint256>(m));
}

Bytes padded(ByteView b, bool with_length) {
  Bytes out;
  if (with_length) append(out, to_be32(uint256(b.size())).view());
  append(out, b);
  out.resize(out.size() + (32 - b.size() % 32) % 32, 0);
  return out;
}

std::size_t head_size(const AbiType& t) { return t.is_dynamic() ? 32 : t.static_size(); }

Result<Bytes> encode_value(const AbiType& t, const AbiValue& v, const std::string& path, int depth);

// Head/tail encoding of a sequence (tuple members, or the elements of an array).
Result<Bytes> encode_sequence(const std::vector<const AbiType*>& types, const std::vector<AbiValue>& values,
                              const std::string& path, int depth) {
  std::size_t heads = 0;
  for (const auto* t : types) heads += head_size(*t);
  Bytes head, tail;
  for (std::size_t i = 0; i < types.size(); ++i) {
    auto enc = encode_value(*types[i], values[i], path + "[" + std::to_string(i) + "]", depth + 1);
    if (!enc) return enc;
    if (types[i]->is_dynamic()) {
      append(head, to_be32(uint256(heads + tail.size())).view());
      append(tail, *enc);
    } else {
      append(head, *enc);
    }
  }
  append(head, tail);
  return head;
}

Result<Bytes> encode_integer(const AbiType& t, const AbiValue& v, const std::string& path) {
  const Int* i = std::get_if<Int>(&v.v);
  if (!i) return mismatch("expected an integer", path);
  bool is_signed = t.kind == Kind::kInt;
  Int lo = is_signed ? -(Int(1) << (t.size - 1)) : Int(0);
  Int hi = is_signed ? (Int(1) << (t.size - 1)) - 1 : (Int(1) << t.size) - 1;
  if (*i < lo || *i > hi) return make_error("out_of_range", "value out of range for " + t.canonical(), path);
  Bytes32 w = int_word(*i);
  return Bytes(w.bytes.begin(), w.bytes.end());
}

Result<Bytes> encode_elementary(const AbiType& t, const AbiValue& v, const std::string& path) {
  switch (t.kind) {
    case Kind::kUint:
    case Kind::kInt: return encode_integer(t, v, path);
    case Kind::kBool: {
      const bool* b = std::get_if<bool>(&v.v);
      if (!b) return mismatch("expected a bool", path);
      Bytes w(32, 0);
      w[31] = *b ? 1 : 0;
      return w;
    }
    case Kind::kAddress: {
      const Address* a = std::get_if<Address>(&v.v);
      if (!a) return mismatch("expected an address", path);
      Bytes w(12, 0);
      append(w, a->view());
      return w;
    }
    case Kind::kFixedBytes: {
      const Bytes* b = std::get_if<Bytes>(&v.v);
      if (!b) return mismatch("expected bytes", path);
      if (b->size() != t.size)
        return make_error("invalid_length", "expected " + std::to_string(t.size) + " bytes", path);
      return padded(*b, false);
    }
    case Kind::kBytes: {
      const Bytes* b = std::get_if<Bytes>(&v.v);
      if (!b) return mismatch("expected bytes", path);
      return padded(*b, true);
    }
    case Kind::kString: {
      const std::string* s = std::get_if<std::string>(&v.v);
      if (!s) return mismatch("expected a string", path);
      return padded(ByteView(reinterpret_cast<const std::uint8_t*>(s->data()), s->size()), true);
    }
    default: return mismatch("not an elementary type", path);
  }
}

Result<Bytes> encode_value(const AbiType& t, const AbiValue& v, const std::string& path, int depth) {
  if (depth > kMaxDepth) return mismatch("value nests too deeply", path);
  if (t.kind != Kind::kArray && t.kind != Kind::kTuple) return encode_elementary(t, v, path);
  const auto* items = std::get_if<std::vector<AbiValue>>(&v.v);
  if (!items) return mismatch("expected a list for " + t.canonical(), path);
  std::vector<const AbiType*> types;
  if (t.kind == Kind::kTuple) {
    if (items->size() != t.components.size()) return mismatch("tuple has the wrong number of members", path);
    for (const auto& c : t.components) types.push_back(&c);
    return encode_sequence(types, *items, path, depth);
  }
  if (t.length && items->size() != *t.length)
    return make_error("wrong_array_length", "expected " + std::to_string(*t.length) + " elements", path);
  types.assign(items->size(), &t.components[0]);
  auto body = encode_sequence(types, *items, path, depth);
  if (!body || t.length) return body;
  Bytes out;
  append(out, to_be32(uint256(items->size())).view());
  append(out, *body);
  return out;
}

// ---- decoding ----

Result<std::size_t> read_size(ByteView frame, std::size_t at, const std::string& path) {
  if (at + 32 > frame.size()) return bad_data("data too short", path);
  ByteView w = frame.subspan(at, 32);
  if (std::any_of(w.begin(), w.begin() + 24, [](std::uint8_t b) { return b != 0; }))
    return bad_data("offset or length too large", path);
  std::uint64_t n = 0;
  for (std::size_t i = 24; i < 32; ++i) n = (n << 8) | w[i];
  if (n > frame.size()) return bad_data("offset or length beyond the data", path);
  return static_cast<std::size_t>(n);
}

// Words of data a decode may still read. Canonical data reads each word at most once; offsets that point
// several values at the same data (allowed by the format) would let a few kilobytes decode to billions of
// values, so reading more words than the data has is refused.
struct Budget {
  std::size_t words;
  bool take(std::size_t n) {
    if (n > words) return false;
    words -= n;
    return true;
  }
};

Result<AbiValue> decode_value(const AbiType& t, ByteView frame, std::size_t at, const std::string& path, int depth,
                              Budget& budget);

Result<std::vector<AbiValue>> decode_sequence(const std::vector<const AbiType*>& types, ByteView frame,
                                              const std::string& path, int depth, Budget& budget) {
  std::vector<AbiValue> out;
  std::size_t head = 0;
  for (std::size_t i = 0; i < types.size(); ++i) {
    const std::string at = path + "[" + std::to_string(i) + "]";
    std::size_t pos = head;
    if (types[i]->is_dynamic()) {
      auto offset = read_size(frame, head, at);
      if (!offset) return offset.error();
      pos = *offset;
    }
    auto v = decode_value(*types[i], frame, pos, at, depth + 1, budget);
    if (!v) return v.error();
    out.push_back(std::move(*v));
    head += head_size(*types[i]);
  }
  return out;
}

Result<AbiValue> decode_word(const AbiType& t, ByteView w, const std::string& path) {
  auto zero = [](ByteView b) { return std::all_of(b.begin(), b.end(), [](std::uint8_t x) { return x == 0; }); };
  switch (t.kind) {
    case Kind::kBool:
      if (!zero(w.first(31)) || w[31] > 1) return bad_data("bool must be 0 or 1", path);
      return AbiValue::boolean(w[31] == 1);
    case Kind::kAddress:
      if (!zero(w.first(12))) return bad_data("address has dirty upper bytes", path);
      return AbiValue::address(Address::from_span(w.subspan(12)));
    case Kind::kFixedBytes:
      if (!zero(w.subspan(t.size))) return bad_data("bytesN has dirty padding", path);
      return AbiValue::bytes(Bytes(w.begin(), w.begin() + t.size));
    default: {
      Int v = Int(from_be(w));
      if (t.kind == Kind::kInt && (w[0] & 0x80)) v -= Int(1) << 256;
      Int lo = t.kind == Kind::kInt ? -(Int(1) << (t.size - 1)) : Int(0);
      Int hi = t.kind == Kind::kInt ? (Int(1) << (t.size - 1)) - 1 : (Int(1) << t.size) - 1;
      if (v < lo || v > hi) return bad_data("integer out of range for " + t.canonical(), path);
      return AbiValue::integer(std::move(v));
    }
  }
}

Result<AbiValue> decode_value(const AbiType& t, ByteView frame, std::size_t at, const std::string& path, int depth,
                              Budget& budget) {
  if (depth > kMaxDepth) return bad_data("data nests too deeply", path);
  const Error reused = bad_data("offsets reuse data: more values than the data holds", path);
  if (at > frame.size()) return bad_data("offset beyond the data", path);
  std::vector<const AbiType*> types;
  switch (t.kind) {
    case Kind::kTuple:
      for (const auto& c : t.components) types.push_back(&c);
      break;
    case Kind::kArray: {
      std::size_t n = t.length.value_or(0);
      if (!t.length) {
        auto len = read_size(frame, at, path);
        if (!len) return len.error();
        if (!budget.take(1)) return reused;
        n = *len;
        at += 32;
      }
      if (n * head_size(t.components[0]) > frame.size() - std::min(at, frame.size()))
        return bad_data("array longer than the data", path);
      types.assign(n, &t.components[0]);
      break;
    }
    case Kind::kBytes:
    case Kind::kString: {
      auto len = read_size(frame, at, path);
      if (!len) return len.error();
      std::size_t padded_len = (*len + 31) / 32 * 32;
      if (at + 32 + padded_len > frame.size()) return bad_data("bytes longer than the data", path);
      if (!budget.take(1 + padded_len / 32)) return reused;
      ByteView body = frame.subspan(at + 32, *len);
      ByteView pad = frame.subspan(at + 32 + *len, padded_len - *len);
      if (std::any_of(pad.begin(), pad.end(), [](std::uint8_t b) { return b != 0; }))
        return bad_data("dirty padding after bytes", path);
      if (t.kind == Kind::kBytes) return AbiValue::bytes(Bytes(body.begin(), body.end()));
      return AbiValue::string(std::string(body.begin(), body.end()));
    }
    default:
      if (at + 32 > frame.size()) return bad_data("data too short", path);
      if (!budget.take(1)) return reused;
      return decode_word(t, frame.subspan(at, 32), path);
  }
  auto items = decode_sequence(types, frame.subspan(at), path, depth, budget);
  if (!items) return items.error();
  return AbiValue::list(std::move(*items));
}

}  // namespace

Result<Bytes> encode(const std::vector<AbiType>& types, const std::vector<AbiValue>& values) {
  if (types.size() != values.size()) return mismatch("wrong number of values", "args");
  std::vector<const AbiType*> ptrs;
  for (const auto& t : types) ptrs.push_back(&t);
  return encode_sequence(ptrs, values, "args", 0);
}

Result<std::vector<AbiValue>> decode(const std::vector<AbiType>& types, ByteView data) {
  std::vector<const AbiType*> ptrs;
  for (const auto& t : types) ptrs.push_back(&t);
  Budget budget{data.size() / 32};
  return decode_sequence(ptrs, data, "args", 0, budget);
}

}  // namespace han::abi
