// libFuzzer target: V3 keystore JSON. Invariants: no crash or sanitizer report; no error quotes the
// password. Harness restriction, for speed: a KDF that would really run with a cost above 2^8 (n·r·p, or
// pbkdf2's c) is skipped — the KDF code is the same for every cost, and at the old bound of 2^12 each such
// input took milliseconds (most of the run's time). Costs the library refuses (n·r·p above 2^24, c above
// 2^21, bad n) are still decrypted: they are refused before any work, and that check is what is fuzzed.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "han/eip712/json_strict.h"
#include "han/eip712/keystore.h"

namespace {

constexpr double kHarnessMaxWork = 256;
constexpr double kLibraryMaxPbkdf2 = 1 << 21;  // keystore.cpp's kMaxPbkdf2Iterations

bool cheap(const nlohmann::json& ks) {
  for (const char* c : {"crypto", "Crypto"}) {
    if (!ks.is_object() || !ks.contains(c) || !ks[c].is_object()) continue;
    const auto& kp = ks[c].contains("kdfparams") ? ks[c]["kdfparams"] : nlohmann::json();
    if (!kp.is_object()) continue;
    auto num = [&](const char* k) -> double {
      return kp.contains(k) && kp[k].is_number() ? kp[k].get<double>() : 1.0;
    };
    const double n = num("n"), r = num("r"), p = num("p"), iterations = num("c");
    if (iterations > kHarnessMaxWork && iterations <= kLibraryMaxPbkdf2) return false;
    if (n * r * p <= kHarnessMaxWork) continue;
    const bool integral = n >= 0 && r >= 0 && p >= 0 && n < 0x1p63 && r <= 0xffffffffu && p <= 0xffffffffu;
    if (integral && han::eip712::check_scrypt_params({static_cast<std::uint64_t>(n), static_cast<std::uint32_t>(r),
                                                      static_cast<std::uint32_t>(p)}).ok())
      return false;  // the library would run it
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto ks = han::eip712::parse_json_strict(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!ks || !cheap(*ks)) return 0;
  constexpr std::string_view kPassword = "fuzz-password-never-printed";
  auto key = han::eip712::decrypt_keystore(*ks, kPassword);
  if (!key && (key.error().detail.find(kPassword) != std::string::npos ||
               key.error().field.find(kPassword) != std::string::npos))
    __builtin_trap();
  return 0;
}
