// Devices (one device, one contributor, contributor-signed), API keys (hashed, roles, revocation) and
// claims hard-disabled at compile time.
#include <gtest/gtest.h>

#include "han/registry/claims.h"
#include "db_backend.h"

using namespace han;
using namespace han::registry;
using namespace han::registry::testing;

namespace {
struct LedgerTest : ::testing::Test {
  TempDir dir;
  std::unique_ptr<Registry> reg = Registry::open(db_in(dir, "r.db"), test_config(), {5000, false}).value();
  PrivateKey wallet = key_from_seed("wallet");
  PrivateKey other_wallet = key_from_seed("other wallet");
  Address device = key_from_seed("device").address();

  Signature sign_binding(const eip712::DeviceBinding& b, const PrivateKey& k) {
    return sign_digest(k, eip712::digest(b, reg->config().domain));
  }
};
}  // namespace

TEST_F(LedgerTest, DeviceBindsToOneContributorOnce) {
  const eip712::DeviceBinding b{device, wallet.address(), 1'700'000'100};
  ASSERT_TRUE(reg->bind_device(b, sign_binding(b, wallet)).ok());
  EXPECT_EQ(reg->device_contributor(device).value(), wallet.address());
  EXPECT_TRUE(reg->bind_device(b, sign_binding(b, wallet)).ok());  // the same request retried
  const eip712::DeviceBinding later{device, wallet.address(), 1'700'000'200};
  EXPECT_EQ(reg->bind_device(later, sign_binding(later, wallet)).error().code, "device_already_bound");
  const eip712::DeviceBinding theft{device, other_wallet.address(), 1'700'000'300};
  EXPECT_EQ(reg->bind_device(theft, sign_binding(theft, other_wallet)).error().code, "device_already_bound");
  EXPECT_EQ(reg->device_contributor(device).value(), wallet.address());
  EXPECT_FALSE(reg->device_contributor(other_wallet.address()).value().has_value());
}

TEST_F(LedgerTest, BindingMustBeSignedByTheContributor) {
  const eip712::DeviceBinding b{device, wallet.address(), 1'700'000'100};
  EXPECT_EQ(reg->bind_device(b, sign_binding(b, other_wallet)).error().code, "invalid_binding_signature");
  Signature garbage;
  EXPECT_EQ(reg->bind_device(b, garbage).error().code, "invalid_binding_signature");
  EXPECT_FALSE(reg->device_contributor(device).value().has_value());
}

TEST_F(LedgerTest, ApiKeysAreHashedAndRoleChecked) {
  const std::string secret = "hk_ingest_0123456789abcdef";
  ASSERT_TRUE(reg->add_api_key("ingest-1", Role::ingest, secret, 1).ok());
  EXPECT_EQ(reg->authenticate(secret).value(), Role::ingest);
  EXPECT_EQ(reg->authenticate("hk_ingest_0123456789abcdeX").error().code, "unauthorized");
  EXPECT_EQ(reg->add_api_key("ingest-1", Role::admin, "another-long-secret-value", 2).error().code, "key_id_exists");
  EXPECT_EQ(reg->add_api_key("short", Role::admin, "short", 2).error().code, "weak_api_key");
  ASSERT_TRUE(reg->revoke_api_key("ingest-1").ok());
  EXPECT_EQ(reg->authenticate(secret).error().code, "unauthorized");
  EXPECT_EQ(reg->revoke_api_key("nope").error().code, "unknown_key_id");
}

// If someone flips kClaimsEnabled this test fails (and so does the static_assert in claims.h).
TEST(Claims, HardDisabled) {
  EXPECT_FALSE(kClaimsEnabled);
  TempDir dir;
  auto reg = Registry::open(db_in(dir, "r.db"), test_config()).value();
  EXPECT_EQ(reg->claim(key_from_seed("anyone").address()).error().code, "claims_disabled");
}
