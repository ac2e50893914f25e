// libFuzzer target: V3 keystore JSON. Invariants: no crash or sanitizer report; no error quotes the
// password. Harness restriction: KDF costs above n·r·p = 2^12 or c = 2^12 are skipped (the library's caps,
// 2^24 and 2^21, are unit-tested; here they would make each run seconds long).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "han/eip712/json_strict.h"
#include "han/eip712/keystore.h"

namespace {

bool cheap(const nlohmann::json& ks) {
  for (const char* c : {"crypto", "Crypto"}) {
    if (!ks.is_object() || !ks.contains(c) || !ks[c].is_object()) continue;
    const auto& kp = ks[c].contains("kdfparams") ? ks[c]["kdfparams"] : nlohmann::json();
    if (!kp.is_object()) continue;
    auto num = [&](const char* k) -> double {
      return kp.contains(k) && kp[k].is_number() ? kp[k].get<double>() : 1.0;
    };
    if (num("n") * num("r") * num("p") > 4096 || num("c") > 4096) return false;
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
