// libFuzzer target: the CSV motion reader. Invariants: no crash or sanitizer report; an accepted motion
// written back as CSV and JSON reads back to the same episodeHash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "han/validator/motion_io.h"

namespace hv = han::validator;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  hv::MotionLimits limits;
  limits.max_bytes = 1u << 20;
  for (int joints : {29, 0}) {
    limits.expected_joints = joints;
    auto m = hv::parse_motion_csv(text, hv::kCsvDefaultFps, limits);
    if (!m) continue;
    const auto hash = hv::episode_hash(*m);
    auto again = hv::parse_motion_csv(hv::write_motion_csv(*m), m->fps, limits);
    auto as_json = hv::parse_motion_json(hv::write_motion_json(*m), limits);
    if (!again || !as_json || hv::episode_hash(*again) != hash || hv::episode_hash(*as_json) != hash) __builtin_trap();
  }
  return 0;
}
