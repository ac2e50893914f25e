// SPEC §4.1 canonical motion bytes and episodeHash.
#include <bit>
#include <cmath>
#include <string_view>

#include "han/eip712/hash.h"
#include "han/validator/motion_io.h"

namespace han::validator {
namespace {

void put_u32(Bytes& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(v >> s));
}

void put_f64(Bytes& out, double x) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  for (int s = 56; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(bits >> s));
}

}  // namespace

Bytes canonical_motion_bytes(const Motion& m) {
  const bool contacts = m.has_contacts();
  const std::size_t joints = m.frames.empty() ? 0 : m.frames.front().joints.size();
  Bytes out;
  out.reserve(9 + 16 + m.frames.size() * ((7 + joints) * 8 + (contacts ? 4 : 0)));
  for (char c : std::string_view("HNMOTION1")) out.push_back(static_cast<std::uint8_t>(c));
  put_u32(out, static_cast<std::uint32_t>(m.frames.size()));
  put_u32(out, static_cast<std::uint32_t>(std::llround(m.fps * 1000.0)));
  put_u32(out, static_cast<std::uint32_t>(joints));
  put_u32(out, contacts ? 4u : 0u);
  for (const MotionFrame& f : m.frames) {
    for (double v : f.root_pos) put_f64(out, v);
    for (double v : f.root_quat_wxyz) put_f64(out, v);
    for (double v : f.joints) put_f64(out, v);
    if (contacts && f.contacts)
      for (std::uint8_t c : *f.contacts) out.push_back(c ? 1 : 0);
  }
  return out;
}

Bytes32 episode_hash(const Motion& m) { return keccak256(canonical_motion_bytes(m)); }

}  // namespace han::validator
