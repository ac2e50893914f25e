// Reward claims are hard-disabled (SPEC §6.3). There is no runtime switch: changing this constant fails
// the static_assert below and the claims test. No code in this project computes a payout.
#pragma once

namespace han::registry {

inline constexpr bool kClaimsEnabled = false;
static_assert(!kClaimsEnabled, "claims are hard-disabled (SPEC §6.3); enabling them needs a new release process");

}  // namespace han::registry
