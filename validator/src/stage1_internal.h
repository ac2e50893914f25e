// Pieces of stage 1 (stage1.cpp), one file each: the per-frame kinematics pass, the kinematic checks,
// contact inference and foot skate.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "stage1_result.h"
#include "resample.h"
#include "smoothing_fit.h"

namespace han::validator::stage1 {

/// The smoothing fit of a motion (stage1_fit.cpp): per frame, the fitted speeds and accelerations the
/// kinematic checks read, and the smoothed motion the inverse dynamics run on.
struct FittedMotion {
  double cutoff_hz = 0;   ///< the −3 dB frequency of the fit actually used
  int half_width = 1;     ///< samples each side
  int joints = 0;
  Motion smoothed;        ///< the fit's values (quaternions renormalised), contact flags as given
  std::vector<double> joint_speed, joint_acc;  ///< frames × joints, |d/dt|, |d²/dt²| (rad/s, rad/s²)
  std::vector<double> root_speed, root_acc;    ///< per frame, m/s and m/s²
  std::vector<double> root_angular_speed;      ///< per frame, rad/s
  std::vector<double> root_jump;               ///< per frame, ‖raw root position − fit‖ (m)
};

FittedMotion fit_motion(const Motion& m, double cutoff_hz);
void fit_rotation(const SmoothingFit& fit, const Motion& m, FittedMotion& out);

/// The highest level the series x[k·stride + offset] stays at or above for `run` consecutive samples
/// (max over i of min over [i, i+run)), and the first sample of that run; NaN (and its sample) when
/// any sample is NaN: a metric that is not a number must fail its check.
std::pair<double, int> persistent_peak(const std::vector<double>& x, std::size_t stride, std::size_t offset, int run);

/// The highest mean of x[k·stride + offset] over `w` consecutive samples (the whole series when shorter;
/// 0 when empty) and the first sample of that window. A NaN sample never wins: callers check finiteness.
std::pair<double, int> window_mean_peak(const std::vector<double>& x, std::size_t stride, std::size_t offset, int w);

/// World positions the checks need, per raw frame (one mj_kinematics each).
struct FrameKinematics {
  int frames = 0;
  int points = 0;
  std::vector<double> sole;          ///< frames × points × 3
  std::vector<double> min_body_z;    ///< lowest body origin (world excluded) per frame
  std::vector<int> min_body;         ///< which body
  std::vector<double> root_height;   ///< root body z per frame
  const double* sole_at(int f, int p) const { return sole.data() + (static_cast<std::size_t>(f) * points + p) * 3; }
};

FrameKinematics frame_kinematics(const mjModel* m, mjData* d, const QposLayout& layout, const Motion& motion,
                                 const ContactLayout& contacts);

/// Collects violations: the first per key (code and joint/body), with a count.
class ViolationLog {
 public:
  /// One rule's statistic for one key (a joint, a body): kept as the code's worst so far, and a
  /// violation when it exceeds `limit` or is NaN. `count`: samples beyond the limit.
  void check(const std::string& code, int key, int frame, double value, double limit, const std::string& detail,
             int count);
  /// The violations, by first frame.
  std::vector<KinematicViolation> sorted(int max_listed) const;
  /// The worst statistic per code.
  std::vector<Reason> checks() const;

 private:
  std::map<std::pair<std::string, int>, KinematicViolation> violations_;
  std::map<std::string, Reason> worst_;
};

/// Samples a peak rule needs beyond its limit: min_violation_s at `fps`, at least 1.
int persistence_frames(const Stage1Config& c, double fps);

void check_joints(const mjModel* m, const QposLayout& layout, const Motion& motion, const FittedMotion& fit,
                  const Stage1Config& c, ViolationLog& log);
void check_root(const Motion& motion, const FittedMotion& fit, const Stage1Config& c, ViolationLog& log);
void check_floor(const mjModel* m, const FrameKinematics& k, const ContactLayout& contacts, const Stage1Config& c,
                 int run, ViolationLog& log);

/// The implied joint torques against the robot's limits, per joint (stage1_torque.cpp); `rate_hz` is
/// the series' sample rate.
void check_torques(const Robot& robot, const Stage1Series& s, double rate_hz, const Stage1Config& c,
                   ViolationLog& log);

using GroupFlags = std::vector<std::array<std::uint8_t, kContactGroups>>;

/// Per frame and group: lowest sole height and mean horizontal sole speed (central differences).
struct GroupMotion {
  std::vector<std::array<double, kContactGroups>> height;
  std::vector<std::array<double, kContactGroups>> speed;
  std::vector<std::array<int, kContactGroups>> points;  ///< points per group (same every frame)
};
GroupMotion group_motion(const FrameKinematics& k, const ContactLayout& contacts, double fps);

/// Contacts for the dynamics: the flags (while the group is low), or inferred from height and speed with
/// hysteresis.
GroupFlags dynamic_contacts(const Motion& motion, const GroupMotion& g, const Stage1Config& c);
/// Static contact for φ: the flags, or height alone (φ's own, stricter thresholds) with hysteresis, eroded.
GroupFlags static_contacts(const Motion& motion, const GroupMotion& g, const Stage1Config& c);
/// φ in cm/s: the mean over the (foot, frame) pairs where both groups of the foot are in static contact of
/// the foot's stance-core speed — the median of its speed (its points' mean horizontal speed) over
/// ±median_half_frames within the same contact; 0 when there are none.
double foot_skate_cm_s(const GroupMotion& g, const GroupFlags& in_contact, int median_half_frames);

}  // namespace han::validator::stage1
