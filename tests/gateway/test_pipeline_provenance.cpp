// SPEC §2 steps 1–3 refusals: each answers its 4xx with {error, detail, field} and records nothing. One
// accepted episode (a short clip, one gate run) lets in-window requests show that they pass: they reach the
// duplicate answer (200) without another gate run.
#include <algorithm>

#include "pipeline_fixture.h"

using namespace han;
using namespace han::gateway;
using namespace han::gateway::testing;

namespace {

struct Provenance : ::testing::Test {
  static PipelineHarness* h;
  static std::string csv;
  static void SetUpTestSuite() {
    h = new PipelineHarness();
    csv = walk_csv(61);
    const Answer a = h->pipeline->submit_episode(h->request(csv));
    ASSERT_EQ(a.status, 201) << a.body.dump();
  }
  static void TearDownTestSuite() {
    delete h;
    h = nullptr;
  }

  // Submits, expects `status` and `error` (and `field` when given), and that nothing changed.
  static void expect_refused(const json& req, int status, const std::string& error, const std::string& field = "*") {
    const std::string before = h->state();
    const auto made = h->signer->signatures_made();
    const Answer a = h->pipeline->submit_episode(req);
    EXPECT_EQ(a.status, status) << a.body.dump();
    EXPECT_EQ(a.body.value("error", ""), error) << a.body.dump();
    if (field != "*") {
      EXPECT_EQ(a.body.value("field", "?"), field) << a.body.dump();
    }
    EXPECT_TRUE(a.body.contains("detail"));
    EXPECT_EQ(h->state(), before);
    EXPECT_EQ(h->signer->signatures_made(), made);
  }
};
PipelineHarness* Provenance::h = nullptr;
std::string Provenance::csv;

TEST_F(Provenance, SignatureMustRecoverABoundDeviceOfThisContributor) {
  // Signed by a key that is bound to nobody.
  expect_refused(h->request(csv, h->now - 60, key_from_seed("stranger")), 403, "device_not_bound", "submissionSignature");
  // A device bound to another contributor.
  const PrivateKey other_device = key_from_seed("other device");
  h->bind(other_device, key_from_seed("other contributor"));
  expect_refused(h->request(csv, h->now - 60, other_device), 403, "device_contributor_mismatch", "contributor");
  // The contributor's own wallet is not its device.
  expect_refused(h->request(csv, h->now - 60, h->contributor), 403, "device_not_bound");
}

TEST_F(Provenance, SignatureCoversEveryField) {
  json tampered = h->request(csv);
  tampered["capturedAt"] = h->now - 61;  // signed over now − 60
  expect_refused(tampered, 403, "device_not_bound");
  json other_task = h->request(csv);
  other_task["task"] = "run";
  expect_refused(other_task, 403, "device_not_bound");
  json other_contributor = h->request(csv);
  other_contributor["contributor"] = key_from_seed("someone").address().checksummed();
  expect_refused(other_contributor, 403, "device_not_bound");
}

TEST_F(Provenance, MalformedSignaturesAre401Or400) {
  json high_s = h->request(csv);
  Signature s = Signature::from_hex(high_s["submissionSignature"].get<std::string>()).value();
  // s → n − s with v flipped recovers the same key but is high-s: refused (EIP-2).
  static const std::uint8_t kN[32] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,
                                      0xFF, 0xFF, 0xFF, 0xFF, 0xFE, 0xBA, 0xAE, 0xDC, 0xE6, 0xAF, 0x48,
                                      0xA0, 0x3B, 0xBF, 0xD2, 0x5E, 0x8C, 0xD0, 0x36, 0x41, 0x41};
  int borrow = 0;
  for (int i = 31; i >= 0; --i) {
    const int d = kN[i] - s.bytes[32 + i] - borrow;
    s.bytes[32 + i] = static_cast<std::uint8_t>(d & 0xFF);
    borrow = d < 0 ? 1 : 0;
  }
  s.bytes[64] = s.bytes[64] == 27 ? 28 : 27;
  high_s["submissionSignature"] = s.hex();
  expect_refused(high_s, 401, "invalid_submission_signature", "submissionSignature");
  json zero = h->request(csv);
  zero["submissionSignature"] = Signature{}.hex();
  expect_refused(zero, 401, "invalid_submission_signature", "submissionSignature");
  json short_sig = h->request(csv);
  short_sig["submissionSignature"] = "0x1234";
  expect_refused(short_sig, 400, "invalid_field", "submissionSignature");
}

TEST_F(Provenance, CapturedAtWindow) {
  const auto& limits = h->config.episodes;
  expect_refused(h->request(csv, h->now + limits.max_future_skew_s + 1, h->device), 403, "captured_in_future",
                 "capturedAt");
  expect_refused(h->request(csv, h->now - limits.max_capture_age_s - 1, h->device), 403, "capture_too_old",
                 "capturedAt");
  // The edges themselves are inside the window (the known episode answers 200).
  EXPECT_EQ(h->pipeline->submit_episode(h->request(csv, h->now + limits.max_future_skew_s, h->device)).status, 200);
  EXPECT_EQ(h->pipeline->submit_episode(h->request(csv, h->now - limits.max_capture_age_s, h->device)).status, 200);
}

TEST_F(Provenance, ParseAndHashErrorsNameTheField) {
  const json good = h->request(csv);
  auto without = [&](const char* key) {
    json r = good;
    r.erase(key);
    return r;
  };
  expect_refused(without("robot"), 400, "missing_field", "robot");
  expect_refused(without("contributor"), 400, "missing_field", "contributor");
  expect_refused(without("capturedAt"), 400, "missing_field", "capturedAt");
  expect_refused(without("submissionSignature"), 400, "missing_field", "submissionSignature");
  expect_refused(without("scores"), 400, "missing_field", "scores");
  expect_refused(without("diversity"), 400, "missing_field", "diversity");
  expect_refused(without("motionCsv"), 400, "missing_field", "motion");
  auto with = [&](const char* key, json v) {
    json r = good;
    r[key] = std::move(v);
    return r;
  };
  expect_refused(with("robot", "atlas"), 400, "unknown_robot", "robot");
  expect_refused(with("contributor", "0x12"), 400, "invalid_field", "contributor");
  expect_refused(with("capturedAt", -5), 400, "invalid_field", "capturedAt");
  expect_refused(with("capturedAt", 1.5), 400, "invalid_field", "capturedAt");
  expect_refused(with("diversity", 1.5), 400, "invalid_field", "diversity");
  expect_refused(with("scores", {{"V1", 0.5}}), 400, "missing_field", "scores.V2");
  expect_refused(with("scores", {{"V1", 0.5}, {"V2", 0.5}, {"V9", 0.1}}), 400, "unknown_field", "scores.V9");
  expect_refused(with("scores", {{"V1", "high"}, {"V2", 0.5}}), 400, "invalid_field", "scores.V1");
  expect_refused(with("embedding", json::array()), 400, "invalid_field", "embedding");
  expect_refused(with("embedding", {1, "x"}), 400, "invalid_field", "embedding[1]");
  expect_refused(with("surprise", 1), 400, "unknown_field", "surprise");
  expect_refused(with("fps", 5), 400, "motion_bad_fps", "fps");
  expect_refused(with("motion", json::object()), 400, "invalid_field", "motion");
  expect_refused(with("episodeHash", Bytes32{}.hex()), 400, "episode_hash_mismatch", "episodeHash");
  expect_refused(with("motionCsv", csv + "1,2,3\n"), 400, "motion_column_count");
  expect_refused(json::array(), 400, "invalid_field");
}

// SPEC §4.1: a CSV motion is 30 fps unless told. Without `fps` the known episode (sent at 30) is that
// episode: 200, nothing new, no gate run; a hash made at another rate is not its hash. A given fps is checked.
TEST_F(Provenance, CsvWithoutFpsIsReadAt30) {
  json untold = h->request(csv);
  untold.erase("fps");
  const std::string before = h->state();
  const Answer a = h->pipeline->submit_episode(untold);
  EXPECT_EQ(a.status, 200) << a.body.dump();
  EXPECT_EQ(a.body["typedData"]["message"].value("episodeHash", ""), csv_hash(csv).hex()) << a.body.dump();
  EXPECT_EQ(h->state(), before);
  validator::MotionLimits limits;
  untold["episodeHash"] = validator::episode_hash(validator::parse_motion_csv(csv, 60, limits).value()).hex();
  expect_refused(untold, 400, "episode_hash_mismatch", "episodeHash");
  json given = h->request(csv);
  given["fps"] = "30";
  expect_refused(given, 400, "invalid_field", "fps");
  given["fps"] = nullptr;
  expect_refused(given, 400, "invalid_field", "fps");
}

// Over episodes.max_duration_s the refusal says how to submit it: in segments.
TEST_F(Provenance, TooLongAnEpisodeIsRefusedWithHowToSegmentIt) {
  std::string long_csv;
  while (std::count(long_csv.begin(), long_csv.end(), '\n') <= 10 * h->config.episodes.max_duration_s + 1) long_csv += csv;
  json req = h->request(csv);
  req["motionCsv"] = long_csv;
  req["fps"] = 10;
  expect_refused(req, 400, "motion_too_long", "motionCsv.frames");
  const Answer a = h->pipeline->submit_episode(req);
  EXPECT_NE(a.body.value("detail", "").find("hanctl segment"), std::string::npos) << a.body.dump();
}

TEST_F(Provenance, EmbeddingAboveTheConfiguredDimension) {
  json big = h->request(csv);
  big["embedding"] = std::vector<double>(h->config.episodes.max_embedding_dim + 1, 0.5);
  expect_refused(big, 400, "invalid_field", "embedding");
}

}  // namespace
