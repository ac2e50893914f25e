#include "han/eip712/rlp.h"

#include <algorithm>

namespace han::rlp {
namespace {

constexpr int kMaxDepth = 64;

Bytes be_minimal(std::uint64_t n) {
  Bytes out;
  for (; n != 0; n >>= 8) out.insert(out.begin(), static_cast<std::uint8_t>(n & 0xff));
  return out;
}

void put_header(Bytes& out, std::size_t len, std::uint8_t short_base) {
  if (len <= 55) {
    out.push_back(static_cast<std::uint8_t>(short_base + len));
    return;
  }
  Bytes l = be_minimal(len);
  out.push_back(static_cast<std::uint8_t>(short_base + 55 + l.size()));
  append(out, l);
}

void encode_into(const Item& item, Bytes& out) {
  if (!item.is_list()) {
    const Bytes& b = item.as_bytes();
    if (b.size() == 1 && b[0] < 0x80) {
      out.push_back(b[0]);
      return;
    }
    put_header(out, b.size(), 0x80);
    append(out, b);
    return;
  }
  Bytes body;
  for (const auto& child : item.as_list()) encode_into(child, body);
  put_header(out, body.size(), 0xc0);
  append(out, body);
}

Error bad(const std::string& detail) { return make_error("invalid_rlp", detail); }

struct Header {
  bool list;
  std::size_t offset;  ///< header length
  std::size_t length;  ///< payload length
};

Result<Header> read_header(ByteView d) {
  if (d.empty()) return bad("unexpected end of data");
  std::uint8_t b = d[0];
  if (b < 0x80) return Header{false, 0, 1};
  bool list = b >= 0xc0;
  std::uint8_t base = list ? 0xc0 : 0x80;
  if (b - base <= 55) return Header{list, 1, static_cast<std::size_t>(b - base)};
  std::size_t n = b - base - 55;
  if (d.size() < 1 + n) return bad("truncated length");
  if (d[1] == 0) return bad("length with leading zeros");
  if (n > 4) return bad("length too large");
  std::size_t len = 0;
  for (std::size_t i = 0; i < n; ++i) len = (len << 8) | d[1 + i];
  if (len <= 55) return bad("long form used for a short length");
  return Header{list, 1 + n, len};
}

Result<Item> decode_one(ByteView d, std::size_t& used, int depth) {
  if (depth > kMaxDepth) return bad("nesting too deep");
  auto h = read_header(d);
  if (!h) return h.error();
  if (h->offset + h->length > d.size()) return bad("item longer than the data");
  used = h->offset + h->length;
  ByteView payload = d.subspan(h->offset, h->length);
  if (!h->list) {
    if (h->offset == 1 && h->length == 1 && payload[0] < 0x80) return bad("single byte below 0x80 must not be wrapped");
    return Item::bytes_of(payload);
  }
  std::vector<Item> items;
  while (!payload.empty()) {
    std::size_t n = 0;
    auto child = decode_one(payload, n, depth + 1);
    if (!child) return child;
    items.push_back(std::move(*child));
    payload = payload.subspan(n);
  }
  return Item::list(std::move(items));
}

}  // namespace

Item Item::uint(const uint256& x) {
  Bytes32 w = to_be32(x);
  auto first = std::find_if(w.bytes.begin(), w.bytes.end(), [](std::uint8_t b) { return b != 0; });
  return bytes(Bytes(first, w.bytes.end()));
}

Bytes encode(const Item& item) {
  Bytes out;
  encode_into(item, out);
  return out;
}

Result<Item> decode(ByteView data) {
  std::size_t used = 0;
  auto item = decode_one(data, used, 0);
  if (!item) return item;
  if (used != data.size()) return bad("trailing bytes after the item");
  return item;
}

Result<uint256> to_uint(const Item& item, const std::string& field) {
  if (item.is_list()) return make_error("invalid_rlp", "expected an integer, got a list", field);
  const Bytes& b = item.as_bytes();
  if (b.size() > 32) return make_error("invalid_rlp", "integer longer than 32 bytes", field);
  if (!b.empty() && b[0] == 0) return make_error("invalid_rlp", "integer with leading zeros", field);
  return from_be(b);
}

}  // namespace han::rlp
