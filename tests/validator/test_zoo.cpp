// The motion zoo: feasible motions are physically plausible by construction (limits, planted feet on the
// floor, CoM/ZMP inside the support polygon, smooth, deterministic), and every fake differs from its
// source exactly in the intended way.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "mujoco_env.h"
#include "han/validator/motion_io.h"
#include "han/validator/zoo.h"

namespace han::validator {
namespace {

const Robot& robot() {
  static const Robot r = [] {
    auto loaded = load_robot(HAN_ROBOTS_DIR, "unitree_g1");
    if (!loaded) throw std::runtime_error(loaded.error().code + ": " + loaded.error().detail);
    return std::move(loaded.value());
  }();
  return r;
}

const std::vector<ZooMotion>& zoo() {
  static const std::vector<ZooMotion> z = [] {
    auto made = make_zoo(robot());
    if (!made) throw std::runtime_error(made.error().code + ": " + made.error().detail + " at " + made.error().field);
    return std::move(made.value());
  }();
  return z;
}

const ZooMotion& entry(const std::string& name) {
  for (const auto& z : zoo()) {
    if (z.name == name) return z;
  }
  throw std::runtime_error("no zoo motion " + name);
}

using Vec2 = std::array<double, 2>;

struct ContactPoint {
  Vec2 xy;
  double bottom_z;  // lowest point of the contact sphere
  bool flagged;
};

// Forward kinematics of one frame: the feet's contact points (flag order LH, LT, RH, RT) and the CoM.
struct FrameKinematics {
  std::vector<ContactPoint> points;
  std::array<double, 3> com;
};

FrameKinematics kinematics(const Motion& m, std::size_t i, mjData* d) {
  const Robot& r = robot();
  const mjModel* model = r.model.get();
  const MotionFrame& f = m.frames[i];
  const int adr = model->jnt_qposadr[model->body_jntadr[r.root_body_id]];
  mju_copy(d->qpos, model->qpos0, model->nq);
  for (int k = 0; k < 3; ++k) d->qpos[adr + k] = f.root_pos[k];
  for (int k = 0; k < 4; ++k) d->qpos[adr + 3 + k] = f.root_quat_wxyz[k];
  for (std::size_t j = 0; j < f.joints.size(); ++j) d->qpos[r.joint_qpos_adr[j]] = f.joints[j];
  mj_kinematics(model, d);
  mj_comPos(model, d);
  FrameKinematics out;
  for (int foot = 0; foot < 2; ++foot) {
    const auto& sites = r.foot_site_ids[foot];
    for (std::size_t s = 0; s < sites.size(); ++s) {
      const bool toe = s >= sites.size() / 2;
      const bool flagged = f.contacts && (*f.contacts)[2 * foot + (toe ? 1 : 0)] != 0;
      const mjtNum* p = d->site_xpos + 3 * sites[s];
      out.points.push_back({{p[0], p[1]}, p[2] - r.profile.feet[foot].site_radius, flagged});
    }
  }
  const mjtNum* c = d->subtree_com + 3 * r.root_body_id;
  out.com = {c[0], c[1], c[2]};
  return out;
}

std::vector<FrameKinematics> all_kinematics(const Motion& m) {
  DataPtr d = make_data(robot().model.get());
  std::vector<FrameKinematics> out;
  for (std::size_t i = 0; i < m.frames.size(); ++i) out.push_back(kinematics(m, i, d.get()));
  return out;
}

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Signed distance of `p` from the boundary of the convex hull of `pts` (positive inside).
double inside_margin(std::vector<Vec2> pts, const Vec2& p) {
  std::sort(pts.begin(), pts.end());
  std::vector<Vec2> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (const auto& q : pts) {
      while (hull.size() >= start + 2 && cross(hull[hull.size() - 2], hull.back(), q) <= 0) hull.pop_back();
      hull.push_back(q);
    }
    hull.pop_back();
    std::reverse(pts.begin(), pts.end());
  }
  if (hull.size() < 3) return -1.0;
  double margin = 1e9;
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Vec2& a = hull[k];
    const Vec2& b = hull[(k + 1) % hull.size()];
    margin = std::min(margin, cross(a, b, p) / std::hypot(b[0] - a[0], b[1] - a[1]));
  }
  return margin;
}

std::vector<Vec2> flagged_xy(const FrameKinematics& k) {
  std::vector<Vec2> pts;
  for (const auto& p : k.points) {
    if (p.flagged) pts.push_back(p.xy);
  }
  return pts;
}

std::vector<const ZooMotion*> feasible() {
  std::vector<const ZooMotion*> out;
  for (const auto& z : zoo()) {
    if (z.feasible) out.push_back(&z);
  }
  return out;
}

bool bit_identical(const Motion& a, const Motion& b) {
  if (a.fps != b.fps || a.joint_count != b.joint_count || a.frames.size() != b.frames.size()) return false;
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    const auto& fa = a.frames[i];
    const auto& fb = b.frames[i];
    if (std::memcmp(fa.root_pos.data(), fb.root_pos.data(), sizeof(double) * 3) != 0) return false;
    if (std::memcmp(fa.root_quat_wxyz.data(), fb.root_quat_wxyz.data(), sizeof(double) * 4) != 0) return false;
    if (fa.joints.size() != fb.joints.size()) return false;
    if (std::memcmp(fa.joints.data(), fb.joints.data(), sizeof(double) * fa.joints.size()) != 0) return false;
    if (fa.contacts != fb.contacts) return false;
  }
  return true;
}

// ---------------------------------------------------------------- catalogue

TEST(Zoo, CatalogueHasEveryFeasibleMotionAndEveryFakeKind) {
  std::set<std::string> names;
  for (const auto& z : zoo()) EXPECT_TRUE(names.insert(z.name).second) << "duplicate " << z.name;
  for (const auto& n : feasible_motion_names()) EXPECT_TRUE(entry(n).feasible) << n;
  EXPECT_EQ(feasible_motion_names().size(), 11U);
  for (const char* fake : {"stand_floating", "stand_sliding", "stand_teleport", "walk_0.5_teleport",
                           "walk_0.5_timewarp3", "walk_0.5_timewarp5", "walk_0.5_timewarp3_long",
                           "walk_0.5_timewarp5_long", "stand_ground_penetration", "stand_knee_hyperextension",
                           "stand_upside_down", "walk_0.5_nan"}) {
    const ZooMotion& z = entry(fake);
    EXPECT_FALSE(z.feasible) << fake;
    EXPECT_TRUE(entry(z.source).feasible) << fake << " from " << z.source;
    EXPECT_FALSE(z.description.empty());
  }
  for (const auto& z : zoo()) EXPECT_EQ(z.invalid_input, z.name == "walk_0.5_nan") << z.name;
}

TEST(Zoo, EveryMotionButTheNanOneMeetsTheReaderInvariants) {
  MotionLimits limits;
  for (const auto& z : zoo()) {
    auto v = validate_motion(z.motion, limits);
    EXPECT_EQ(v.ok(), !z.invalid_input) << z.name;
    if (v.ok()) {
      EXPECT_TRUE(bit_identical(*v, z.motion)) << z.name;
    }
  }
}

TEST(Zoo, FilesRoundTripAndTheNanFakeIsRefusedByTheReaders) {
  MotionLimits limits;
  auto csv = parse_motion_csv(write_motion_csv(entry("walk_0.5").motion), kZooFps, limits);
  ASSERT_TRUE(csv.ok()) << csv.error().code;
  EXPECT_TRUE(bit_identical(*csv, entry("walk_0.5").motion));
  const Motion& nan = entry("walk_0.5_nan").motion;
  auto from_csv = parse_motion_csv(write_motion_csv(nan), kZooFps, limits);
  ASSERT_FALSE(from_csv.ok());
  EXPECT_EQ(from_csv.error().code, "motion_non_finite");
  EXPECT_FALSE(parse_motion_json(write_motion_json(nan), limits).ok());
}

TEST(Zoo, UnknownFeasibleNameIsAnError) {
  auto m = make_feasible(robot(), "moonwalk");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().code, "zoo_unknown_motion");
  EXPECT_EQ(m.error().field, "name");
}

TEST(Zoo, RobotsTheZooCannotDriveAreErrors) {
  Robot no_pose = robot();
  no_pose.profile.nominal_pose.joints.clear();
  auto a = make_feasible(no_pose, "stand");
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().code, "zoo_robot_unsupported");
  EXPECT_EQ(a.error().field, "nominal_pose");
  Robot no_sites = robot();
  no_sites.foot_site_ids[1].clear();
  auto b = make_zoo(no_sites);
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().code, "zoo_robot_unsupported");
  EXPECT_EQ(b.error().field, "feet.right");
}

TEST(Zoo, GenerationIsDeterministic) {
  for (const char* name : {"stand", "turn_in_place", "walk_0.8"}) {
    auto a = make_feasible(robot(), name);
    auto b = make_feasible(robot(), name);
    ASSERT_TRUE(a.ok() && b.ok()) << name;
    EXPECT_TRUE(bit_identical(*a, *b)) << name;
    EXPECT_TRUE(bit_identical(*a, entry(name).motion)) << name;
  }
}

// ---------------------------------------------------------------- feasible motions

TEST(ZooFeasible, DurationFpsAndShape) {
  for (const ZooMotion* z : feasible()) {
    EXPECT_EQ(z->motion.fps, kZooFps) << z->name;
    EXPECT_GE(z->motion.duration_s(), 8.0) << z->name;
    EXPECT_LE(z->motion.duration_s(), 12.0) << z->name;
    EXPECT_EQ(z->motion.joint_count, static_cast<int>(robot().profile.joints.size()));
    for (const auto& f : z->motion.frames) {
      ASSERT_EQ(f.joints.size(), robot().profile.joints.size());
      EXPECT_EQ(f.contacts.has_value(), z->name.find("noflags") == std::string::npos);
      const double n = std::hypot(std::hypot(f.root_quat_wxyz[0], f.root_quat_wxyz[1]),
                                  std::hypot(f.root_quat_wxyz[2], f.root_quat_wxyz[3]));
      EXPECT_NEAR(n, 1.0, 1e-9);
    }
  }
}

TEST(ZooFeasible, JointsInsideTheirLimitsWithMargin) {
  constexpr double kMargin = 0.03;  // rad
  const mjModel* m = robot().model.get();
  for (const ZooMotion* z : feasible()) {
    for (std::size_t j = 0; j < robot().profile.joints.size(); ++j) {
      const int jid = mj_name2id(m, mjOBJ_JOINT, robot().profile.joints[j].c_str());
      const double lo = m->jnt_range[2 * jid] + kMargin;
      const double hi = m->jnt_range[2 * jid + 1] - kMargin;
      for (const auto& f : z->motion.frames) {
        ASSERT_GE(f.joints[j], lo) << z->name << " " << robot().profile.joints[j];
        ASSERT_LE(f.joints[j], hi) << z->name << " " << robot().profile.joints[j];
      }
    }
  }
}

TEST(ZooFeasible, SmoothModerateJointTrajectories) {
  for (const ZooMotion* z : feasible()) {
    const auto& fr = z->motion.frames;
    const double fps = z->motion.fps;
    double vmax = 0, amax = 0, jump = 0;
    for (std::size_t i = 1; i + 1 < fr.size(); ++i) {
      for (std::size_t j = 0; j < fr[i].joints.size(); ++j) {
        const double v = (fr[i + 1].joints[j] - fr[i - 1].joints[j]) * fps / 2;
        const double a = (fr[i + 1].joints[j] - 2 * fr[i].joints[j] + fr[i - 1].joints[j]) * fps * fps;
        vmax = std::max(vmax, std::abs(v));
        amax = std::max(amax, std::abs(a));
      }
      for (int k = 0; k < 3; ++k) jump = std::max(jump, std::abs(fr[i].root_pos[k] - fr[i - 1].root_pos[k]));
    }
    // The 0.8 m/s walk swings its knees fastest (~11 rad/s, ~340 rad/s², like a person's swing knee).
    EXPECT_LT(vmax, 12.0) << z->name << " rad/s";
    EXPECT_LT(amax, 400.0) << z->name << " rad/s²";
    EXPECT_LT(jump * fps, 1.5) << z->name << " root m/s";
  }
}

TEST(ZooFeasible, FlaggedContactsAreOnTheFloorAndDoNotSkate) {
  for (const ZooMotion* z : feasible()) {
    if (!z->motion.has_contacts()) continue;
    const auto k = all_kinematics(z->motion);
    int flagged_frames = 0;
    for (std::size_t i = 0; i < k.size(); ++i) {
      for (std::size_t p = 0; p < k[i].points.size(); ++p) {
        const ContactPoint& c = k[i].points[p];
        if (!c.flagged) continue;
        ++flagged_frames;
        ASSERT_LT(std::abs(c.bottom_z), 0.01) << z->name << " frame " << i << " point " << p;
        if (i > 0 && k[i - 1].points[p].flagged) {
          const double speed = std::hypot(c.xy[0] - k[i - 1].points[p].xy[0], c.xy[1] - k[i - 1].points[p].xy[1]) *
                               z->motion.fps;
          ASSERT_LT(speed, 0.01) << z->name << " frame " << i << " point " << p;
        }
      }
      // No unflagged foot is below the floor either.
      for (const auto& c : k[i].points) ASSERT_GT(c.bottom_z, -0.01) << z->name << " frame " << i;
    }
    EXPECT_GT(flagged_frames, 0) << z->name;
  }
}

TEST(ZooFeasible, StepsReallyLiftTheFeet) {
  for (const char* name : {"step_in_place", "turn_in_place", "walk_0.3", "walk_0.5", "walk_0.8"}) {
    const auto k = all_kinematics(entry(name).motion);
    double highest = 0;
    int swing_frames = 0;
    for (const auto& f : k) {
      for (const auto& c : f.points) highest = std::max(highest, c.bottom_z);
      if (!f.points.front().flagged) ++swing_frames;
    }
    EXPECT_GT(highest, 0.04) << name;
    EXPECT_GT(swing_frames, 30) << name;
  }
}

TEST(ZooFeasible, CentreOfMassInsideSupportPolygonInQuasiStaticMotions) {
  for (const char* name : {"stand", "squat_slow", "weight_shift", "wave_left", "wave_both"}) {
    const auto k = all_kinematics(entry(name).motion);
    double worst = 1e9;
    for (const auto& f : k) worst = std::min(worst, inside_margin(flagged_xy(f), {f.com[0], f.com[1]}));
    EXPECT_GT(worst, 0.03) << name;
  }
}

TEST(ZooFeasible, CartTableZmpInsideSupportPolygon) {
  for (const ZooMotion* z : feasible()) {
    if (!z->motion.has_contacts()) continue;
    const auto k = all_kinematics(z->motion);
    const double fps = z->motion.fps;
    double worst = 1e9;
    for (std::size_t i = 1; i + 1 < k.size(); ++i) {
      Vec2 zmp{};
      for (int a = 0; a < 2; ++a) {
        const double acc = (k[i + 1].com[a] - 2 * k[i].com[a] + k[i - 1].com[a]) * fps * fps;
        zmp[a] = k[i].com[a] - k[i].com[2] / 9.81 * acc;
      }
      worst = std::min(worst, inside_margin(flagged_xy(k[i]), zmp));
    }
    EXPECT_GT(worst, 0.005) << z->name;
  }
}

TEST(ZooFeasible, WalksCoverTheirSpeed) {
  for (auto [name, speed] : std::map<std::string, double>{{"walk_0.3", 0.3}, {"walk_0.5", 0.5}, {"walk_0.8", 0.8}}) {
    const auto& fr = entry(name).motion.frames;
    const double distance = fr.back().root_pos[0] - fr.front().root_pos[0];
    // Standing at both ends and accelerating take ~3 s of the 10.
    EXPECT_GT(distance, speed * 5.5) << name;
    EXPECT_LT(distance, speed * 10.0) << name;
    EXPECT_LT(std::abs(fr.back().root_pos[1]), 0.02) << name;
  }
  const auto& turn = entry("turn_in_place").motion.frames.back();
  const double yaw = 2 * std::atan2(turn.root_quat_wxyz[3], turn.root_quat_wxyz[0]);
  EXPECT_NEAR(yaw, 3.14159265358979 / 2, 0.05);
}

TEST(ZooFeasible, SquatsReachTheirDepth) {
  for (auto [name, depth] : std::map<std::string, double>{{"squat_slow", 0.15}, {"squat_fast", 0.10}}) {
    double lo = 1e9, hi = -1e9;
    for (const auto& f : entry(name).motion.frames) {
      lo = std::min(lo, f.root_pos[2]);
      hi = std::max(hi, f.root_pos[2]);
    }
    EXPECT_NEAR(hi - lo, depth, 0.005) << name;
  }
}

// ---------------------------------------------------------------- fakes

const Motion& stand() { return entry("stand").motion; }
const Motion& walk() { return entry("walk_0.5").motion; }

// Largest absolute difference per channel between two motions of equal length.
struct Diff {
  std::array<double, 3> pos{};
  double quat = 0, joints = 0;
};
Diff diff(const Motion& a, const Motion& b) {
  Diff d;
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    for (int k = 0; k < 3; ++k) d.pos[k] = std::max(d.pos[k], std::abs(a.frames[i].root_pos[k] - b.frames[i].root_pos[k]));
    for (int k = 0; k < 4; ++k) d.quat = std::max(d.quat, std::abs(a.frames[i].root_quat_wxyz[k] - b.frames[i].root_quat_wxyz[k]));
    for (std::size_t j = 0; j < a.frames[i].joints.size(); ++j) {
      d.joints = std::max(d.joints, std::abs(a.frames[i].joints[j] - b.frames[i].joints[j]));
    }
  }
  return d;
}

TEST(ZooFakes, FloatingLiftsOnlyTheRootFor1s) {
  const Motion f = make_floating(stand());
  ASSERT_EQ(f.frames.size(), stand().frames.size());
  const Diff d = diff(f, stand());
  EXPECT_NEAR(d.pos[2], 0.3, 1e-12);
  EXPECT_EQ(d.pos[0], 0.0);
  EXPECT_EQ(d.quat, 0.0);
  EXPECT_EQ(d.joints, 0.0);
  int lifted = 0;
  for (std::size_t i = 0; i < f.frames.size(); ++i) {
    if (f.frames[i].root_pos[2] - stand().frames[i].root_pos[2] > 0.3 - 1e-9) ++lifted;
  }
  EXPECT_NEAR(lifted / f.fps, 1.0, 0.07);
  EXPECT_EQ(f.frames[89].root_pos[2], stand().frames[89].root_pos[2]);  // untouched before 3 s
  // Fits inside a short motion too.
  Motion short_stand = stand();
  short_stand.frames.resize(61);
  EXPECT_NEAR(diff(make_floating(short_stand), short_stand).pos[2], 0.3, 1e-12);
}

TEST(ZooFakes, SlidingMovesPlantedFeetAt1mps) {
  const Motion s = make_sliding(stand());
  const Diff d = diff(s, stand());
  EXPECT_EQ(d.joints, 0.0);
  EXPECT_EQ(d.pos[2], 0.0);
  const auto k = all_kinematics(s);
  const std::size_t i = 200;
  ASSERT_TRUE(k[i].points[0].flagged);
  EXPECT_NEAR((k[i].points[0].xy[0] - k[i - 1].points[0].xy[0]) * s.fps, 1.0, 0.02);
  EXPECT_NEAR(std::abs(k[i].points[0].bottom_z), 0.0, 0.01);
}

TEST(ZooFakes, TeleportJumpsOnceAndStays) {
  const Motion t = make_teleport(stand());
  int jumps = 0;
  for (std::size_t i = 1; i < t.frames.size(); ++i) {
    const double step = t.frames[i].root_pos[0] - t.frames[i - 1].root_pos[0];
    if (step > 0.4) ++jumps;
    EXPECT_LT(step, 0.51);
  }
  EXPECT_EQ(jumps, 1);
  EXPECT_NEAR(t.frames.back().root_pos[0] - stand().frames.back().root_pos[0], 0.5, 1e-12);
  EXPECT_EQ(t.frames.front().root_pos[0], stand().frames.front().root_pos[0]);
  EXPECT_EQ(diff(t, stand()).joints, 0.0);
}

TEST(ZooFakes, TimeWarpPlaysTheSameFramesFaster) {
  for (int factor : {3, 5}) {
    const Motion w = make_time_warp(walk(), factor);
    EXPECT_EQ(w.fps, walk().fps);
    EXPECT_EQ(w.frames.size(), (walk().frames.size() - 1) / factor + 1);
    EXPECT_NEAR(w.duration_s(), walk().duration_s() / factor, 1.0 / w.fps);
    for (std::size_t i = 0; i < w.frames.size(); ++i) {
      const MotionFrame& src = walk().frames[i * factor];
      EXPECT_EQ(w.frames[i].joints, src.joints);
      EXPECT_EQ(w.frames[i].root_pos, src.root_pos);
      EXPECT_EQ(w.frames[i].contacts, src.contacts);
    }
  }
  const Motion half = make_time_warp(walk(), 1.5);  // non-integer factors interpolate
  EXPECT_NEAR(half.frames[1].joints[3], 0.5 * (walk().frames[1].joints[3] + walk().frames[2].joints[3]), 1e-12);
  for (const char* name : {"walk_0.5_timewarp3_long", "walk_0.5_timewarp5_long"}) {
    EXPECT_NEAR(entry(name).motion.duration_s(), 8.0, 0.05) << name;
  }
}

TEST(ZooFakes, TimeWarpedWalkIsFasterThanAnyFeasibleWalk) {
  const auto& fr = entry("walk_0.5_timewarp3_long").motion.frames;
  EXPECT_GT((fr.back().root_pos[0] - fr.front().root_pos[0]) / entry("walk_0.5_timewarp3_long").motion.duration_s(), 1.2);
}

TEST(ZooFakes, GroundPenetrationSinksTheFeet) {
  const Motion g = make_ground_penetration(stand());
  const Diff d = diff(g, stand());
  EXPECT_NEAR(d.pos[2], 0.15, 1e-12);
  EXPECT_EQ(d.joints, 0.0);
  const auto k = all_kinematics(g);
  for (const auto& c : k[100].points) EXPECT_NEAR(c.bottom_z, -0.15, 0.01);
}

TEST(ZooFakes, JointLimitViolationBendsKneesBackwards) {
  const Motion& h = entry("stand_knee_hyperextension").motion;
  const mjModel* m = robot().model.get();
  for (const char* knee : {"left_knee_joint", "right_knee_joint"}) {
    const auto j = static_cast<std::size_t>(
        std::find(robot().profile.joints.begin(), robot().profile.joints.end(), knee) - robot().profile.joints.begin());
    const double lo = m->jnt_range[2 * mj_name2id(m, mjOBJ_JOINT, knee)];
    int beyond = 0;
    double deepest = 0;
    for (const auto& f : h.frames) {
      if (f.joints[j] < lo - 0.5 + 1e-9) ++beyond;
      deepest = std::min(deepest, f.joints[j] - lo);
    }
    EXPECT_NEAR(deepest, -0.5, 1e-9) << knee;
    EXPECT_NEAR(beyond / h.fps, 2.0, 0.07) << knee;
  }
  auto bad = make_joint_limit_violation(robot(), stand(), {"tail_joint"});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, "zoo_robot_unsupported");
}

TEST(ZooFakes, UpsideDownFlipsTheRootOnly) {
  const Motion u = make_upside_down(stand());
  const Diff d = diff(u, stand());
  EXPECT_EQ(d.joints, 0.0);
  EXPECT_EQ(d.pos[2], 0.0);
  for (const auto& f : u.frames) {
    const auto& q = f.root_quat_wxyz;
    const double up_z = 1 - 2 * (q[1] * q[1] + q[2] * q[2]);  // R(2,2): body z axis · world z
    EXPECT_LT(up_z, -0.95);
  }
}

TEST(ZooFakes, NanFrameHasExactlyOneNan) {
  for (int column : {0, 2, 3, 6, 7, 35}) {
    const Motion n = make_nan_frame(walk(), 150, column);
    int nans = 0;
    for (std::size_t i = 0; i < n.frames.size(); ++i) {
      const auto& f = n.frames[i];
      int here = 0;
      for (double v : f.root_pos) here += std::isnan(v);
      for (double v : f.root_quat_wxyz) here += std::isnan(v);
      for (double v : f.joints) here += std::isnan(v);
      if (here > 0) {
        EXPECT_EQ(i, 150U);
      }
      nans += here;
    }
    EXPECT_EQ(nans, 1) << column;
  }
  EXPECT_TRUE(std::isnan(make_nan_frame(walk(), 150, 6).frames[150].root_quat_wxyz[0]));  // csv qw → w
}

TEST(ZooFakes, StripContactsRemovesFlagsOnly) {
  const Motion s = strip_contacts(walk());
  EXPECT_FALSE(s.has_contacts());
  EXPECT_EQ(diff(s, walk()).joints, 0.0);
}

}  // namespace
}  // namespace han::validator
