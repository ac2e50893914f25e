// Motion readers, writers, canonical bytes and episodeHash (SPEC §4.1, §2 step 1).
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <limits>

#include "han/eip712/hash.h"
#include "han/validator/motion_io.h"
#include "test_motion_util.h"

namespace han::validator {
namespace {

using testing::synthetic_motion;

Motion valid(Motion m) {
  auto v = validate_motion(std::move(m), MotionLimits{});
  EXPECT_TRUE(v.ok()) << (v.ok() ? "" : v.error().code + " " + v.error().field);
  return std::move(v).value();
}

TEST(MotionIo, JsonAndCsvOfTheSameMotionGiveTheSameHash) {
  const Motion m = valid(synthetic_motion(12));
  auto j = parse_motion_json(write_motion_json(m), {});
  auto c = parse_motion_csv(write_motion_csv(m), 30, {});
  ASSERT_TRUE(j.ok()) << j.error().code << " " << j.error().field;
  ASSERT_TRUE(c.ok()) << c.error().code << " " << c.error().field;
  EXPECT_EQ(episode_hash(*j), episode_hash(m));
  EXPECT_EQ(episode_hash(*c), episode_hash(m));
  EXPECT_EQ(canonical_motion_bytes(*c), canonical_motion_bytes(*j));
}

TEST(MotionIo, ContactFlagsRoundTripThroughBothEncodings) {
  const Motion m = valid(synthetic_motion(6, 29, 50, true));
  auto j = parse_motion_json(write_motion_json(m), {});
  auto c = parse_motion_csv(write_motion_csv(m), 50, {});
  ASSERT_TRUE(j.ok() && c.ok());
  EXPECT_TRUE(c->has_contacts());
  EXPECT_EQ(episode_hash(*j), episode_hash(m));
  EXPECT_EQ(episode_hash(*c), episode_hash(m));
  EXPECT_EQ((*c->frames[3].contacts)[1], 1);
}

TEST(MotionIo, CsvUsesXyzwOrder) {
  std::string row = "0,0,0.8,0.1,0.2,0.3,0.9273618495495704";
  for (int j = 0; j < 29; ++j) row += ",0";
  auto c = parse_motion_csv(row + "\n" + row + "\n", 30, {});
  ASSERT_TRUE(c.ok()) << c.error().code;
  EXPECT_DOUBLE_EQ(c->frames[0].root_quat_wxyz[0], 0.9273618495495704);
  EXPECT_DOUBLE_EQ(c->frames[0].root_quat_wxyz[1], 0.1);
  EXPECT_DOUBLE_EQ(c->frames[0].root_quat_wxyz[3], 0.3);
}

TEST(MotionIo, AnyChangedNumberChangesTheHash) {
  const Motion m = valid(synthetic_motion(3, 29, 30, true));
  const Bytes32 h = episode_hash(m);
  auto changed = [&](auto edit) {
    Motion c = m;
    edit(c);
    return episode_hash(c) != h;
  };
  EXPECT_TRUE(changed([](Motion& c) { c.frames[1].root_pos[2] = std::nextafter(c.frames[1].root_pos[2], 2.0); }));
  EXPECT_TRUE(changed([](Motion& c) { c.frames[2].root_quat_wxyz[3] += 1e-12; }));
  EXPECT_TRUE(changed([](Motion& c) { c.frames[0].joints[28] += 1e-15; }));
  EXPECT_TRUE(changed([](Motion& c) { (*c.frames[2].contacts)[0] ^= 1; }));
  EXPECT_TRUE(changed([](Motion& c) { c.fps = 30.001; }));
  EXPECT_TRUE(changed([](Motion& c) { c.frames.pop_back(); }));
  EXPECT_FALSE(changed([](Motion& c) { c.fps = 30.0000001; }));  // round(fps·1000) is the encoding
}

void put_be64(Bytes& b, double x) {
  const auto u = std::bit_cast<std::uint64_t>(x);
  for (int s = 56; s >= 0; s -= 8) b.push_back(static_cast<std::uint8_t>(u >> s));
}

TEST(MotionIo, CanonicalBytesOfATwoFrameMotionByHand) {
  Motion m;
  m.fps = 29.97;
  m.joint_count = 1;
  m.frames.resize(2);
  m.frames[0].root_pos = {1, 2, 3};
  m.frames[0].joints = {0.5};
  m.frames[0].contacts = std::array<std::uint8_t, 4>{1, 0, 0, 1};
  m.frames[1].root_pos = {-1, 0, 0.25};
  m.frames[1].root_quat_wxyz = {0, 0, 0, 1};
  m.frames[1].joints = {-2};
  m.frames[1].contacts = std::array<std::uint8_t, 4>{0, 1, 1, 0};
  Bytes want = {'H', 'N', 'M', 'O', 'T', 'I', 'O', 'N', '1',
                0, 0, 0, 2,             // frames
                0, 0, 0x75, 0x12,       // round(29.97·1000) = 29970 = 0x7512
                0, 0, 0, 1,             // joints
                0, 0, 0, 4};            // contact flags
  // 1.0 = 0x3FF0000000000000: checks the big-endian float64 layout independently of put_be64.
  Bytes one = {0x3F, 0xF0, 0, 0, 0, 0, 0, 0};
  Bytes f0;
  for (double x : {1.0, 2.0, 3.0, 1.0, 0.0, 0.0, 0.0, 0.5}) put_be64(f0, x);
  ASSERT_TRUE(std::equal(one.begin(), one.end(), f0.begin()));
  append(want, f0);
  for (std::uint8_t c : {1, 0, 0, 1}) want.push_back(c);
  for (double x : {-1.0, 0.0, 0.25, 0.0, 0.0, 0.0, 1.0, -2.0}) put_be64(want, x);
  for (std::uint8_t c : {0, 1, 1, 0}) want.push_back(c);
  EXPECT_EQ(canonical_motion_bytes(m), want);
  EXPECT_EQ(want.size(), 25u + 2 * (8 * 8 + 4));
  EXPECT_EQ(episode_hash(m), keccak256(want));
}

TEST(MotionIo, NoContactFlagsMeansCountZeroAndNoFlagBytes) {
  Motion m = valid(synthetic_motion(2, 29));
  const Bytes b = canonical_motion_bytes(m);
  EXPECT_EQ(b.size(), 25u + 2 * 36 * 8);
  EXPECT_EQ(b[24], 0);
}

TEST(MotionIo, WrittenMotionReadsBackBitIdentical) {
  Motion m = synthetic_motion(5);
  m.frames[2].root_quat_wxyz = {0.7, 0.1, 0.1, 0.7};  // norm ≈ 0.99995: renormalised once
  const Motion v = valid(m);
  auto again = parse_motion_json(write_motion_json(v), {});
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(canonical_motion_bytes(*again), canonical_motion_bytes(v));
  const auto& q = v.frames[2].root_quat_wxyz;
  EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-15);
}

// ---- bad input: the right code and the right place.

std::string csv_rows(int rows, int columns, const std::string& override_cell = "", int at_row = -1,
                     int at_col = -1) {
  std::string out;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      if (c) out += ",";
      if (r == at_row && c == at_col) out += override_cell;
      else if (c == 6) out += "1";     // qw
      else if (c == 2) out += "0.8";
      else out += "0";
    }
    out += "\n";
  }
  return out;
}

void expect_error(const Result<Motion>& r, const std::string& code, const std::string& field) {
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, code);
  EXPECT_EQ(r.error().field, field);
}

TEST(MotionIoErrors, CsvWrongColumnCount) {
  expect_error(parse_motion_csv(csv_rows(3, 35), 30, {}), "motion_column_count", "row 1");
  std::string text = csv_rows(2, 36) + csv_rows(1, 37);
  expect_error(parse_motion_csv(text, 30, {}), "motion_column_count", "row 3");
}

TEST(MotionIoErrors, CsvNanAndInfNameRowAndColumn) {
  expect_error(parse_motion_csv(csv_rows(4, 36, "nan", 2, 9), 30, {}), "motion_non_finite", "row 3, column 10");
  expect_error(parse_motion_csv(csv_rows(4, 36, "-inf", 0, 0), 30, {}), "motion_non_finite", "row 1, column 1");
  expect_error(parse_motion_csv(csv_rows(4, 36, "1e999", 3, 35), 30, {}), "motion_non_finite", "row 4, column 36");
  expect_error(parse_motion_csv(csv_rows(4, 36, "abc", 1, 7), 30, {}), "motion_parse_error", "row 2, column 8");
}

TEST(MotionIoErrors, CsvQuaternion) {
  std::string zero = csv_rows(3, 36, "0", 1, 6);  // qw = 0 and the rest 0: zero quaternion
  expect_error(parse_motion_csv(zero, 30, {}), "motion_bad_quaternion", "row 2");
  expect_error(parse_motion_csv(csv_rows(3, 36, "1.01", 2, 6), 30, {}), "motion_bad_quaternion", "row 3");
  auto ok = parse_motion_csv(csv_rows(3, 36, "1.0009", 2, 6), 30, {});
  ASSERT_TRUE(ok.ok());
  EXPECT_DOUBLE_EQ(ok->frames[2].root_quat_wxyz[0], 1.0);
}

TEST(MotionIoErrors, CsvTooFewFramesAndFps) {
  expect_error(parse_motion_csv(csv_rows(1, 36), 30, {}), "motion_too_few_frames", "frames");
  MotionLimits lim;
  lim.min_frames = 10;
  expect_error(parse_motion_csv(csv_rows(9, 36), 30, lim), "motion_too_few_frames", "frames");
  expect_error(parse_motion_csv(csv_rows(5, 36), 9.5, {}), "motion_bad_fps", "fps");
  expect_error(parse_motion_csv(csv_rows(5, 36), 241, {}), "motion_bad_fps", "fps");
  EXPECT_TRUE(parse_motion_csv(csv_rows(5, 36), 240, {}).ok());
  EXPECT_TRUE(parse_motion_csv(csv_rows(5, 36), 10, {}).ok());
}

TEST(MotionIoErrors, DurationAboveMaximum) {
  MotionLimits lim;
  lim.max_duration_s = 0.1;
  expect_error(parse_motion_csv(csv_rows(5, 36), 30, lim), "motion_too_long", "frames");  // 4/30 s
  EXPECT_TRUE(parse_motion_csv(csv_rows(4, 36), 30, lim).ok());                           // 3/30 s
}

TEST(MotionIoErrors, JointCountDiffersFromTheRobot) {
  MotionLimits lim;
  lim.expected_joints = 23;
  expect_error(parse_motion_csv(csv_rows(3, 36), 30, lim), "motion_column_count", "row 1");
  Motion m = synthetic_motion(3);
  m.frames[1].joints.pop_back();
  expect_error(parse_motion_json(write_motion_json(m), {}), "motion_joint_count", "frames[1].joints");
}

TEST(MotionIoErrors, CsvBadContactFlag) {
  expect_error(parse_motion_csv(csv_rows(3, 40, "2", 1, 38), 30, {}), "motion_bad_contact_flag",
               "row 2, column 39");
}

TEST(MotionIoErrors, JsonNamesTheField) {
  Motion m = synthetic_motion(4);
  std::string text = write_motion_json(m);
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const auto p = t.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    t.replace(p, from.size(), to);
    return parse_motion_json(t, {});
  };
  expect_error(parse_motion_json("{\"fps\":30,\"frames\":[", {}), "motion_parse_error", "byte 21");
  expect_error(parse_motion_json("[1]", {}), "motion_parse_error", "");
  expect_error(parse_motion_json("{\"frames\":[]}", {}), "motion_parse_error", "fps");
  expect_error(with("\"fps\":30.0", "\"fps\":300"), "motion_bad_fps", "fps");
  expect_error(with("\"root_pos\":[", "\"root_pos\":[1,"), "motion_column_count", "frames[0].root_pos");
  expect_error(with("\"root_quat_wxyz\":[", "\"root_quat_wxyz\":[\"x\","), "motion_column_count",
               "frames[0].root_quat_wxyz");
  expect_error(with("\"joints\":[", "\"joints\":[null,"), "motion_parse_error", "frames[0].joints[0]");
  expect_error(with("\"joints\":[", "\"joints\":[1e999,"), "motion_non_finite", "frames[0].joints[0]");
  expect_error(with("\"root_quat_wxyz\":[", "\"root_quat_wxyz\":[0,0,0,0],\"x\":["), "motion_bad_quaternion",
               "frames[0].root_quat_wxyz");
}

TEST(MotionIoErrors, ProgrammaticMotionNamesFrameAndColumn) {
  Motion m = synthetic_motion(5);
  m.frames[3].joints[7] = std::numeric_limits<double>::quiet_NaN();
  auto r = validate_motion(m, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, "motion_non_finite");
  EXPECT_EQ(r.error().field, "frames[3].joints[7]");
  m = synthetic_motion(5, 29, 30, true);
  m.frames[2].contacts.reset();
  r = validate_motion(m, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, "motion_bad_contact_flag");
  EXPECT_EQ(r.error().field, "frames[2].contacts");
}

TEST(MotionIoErrors, JointNamesMustMatchTheRobot) {
  MotionLimits lim;
  for (int j = 0; j < 29; ++j) lim.joint_names.push_back("j" + std::to_string(j));
  std::vector<std::string> names = lim.joint_names;
  const Motion m = synthetic_motion(3);
  EXPECT_TRUE(parse_motion_json(write_motion_json(m, names), lim).ok());
  names[4] = "other";
  expect_error(parse_motion_json(write_motion_json(m, names), lim), "motion_joint_names", "joint_names[4]");
}

}  // namespace
}  // namespace han::validator
