// Pieces of stage 1 (stage1.cpp), one file each: the per-frame kinematics pass, the kinematic checks,
// contact inference and foot skate.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "han/validator/stage1.h"

namespace han::validator::stage1 {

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
  /// `value` beyond `limit` at `frame`; the worst value (by magnitude of the excess) is kept.
  void add(const std::string& code, int key, int frame, double value, double limit, const std::string& detail);
  std::vector<KinematicViolation> sorted(int max_listed) const;

 private:
  std::map<std::pair<std::string, int>, KinematicViolation> first_;
};

void check_joints(const mjModel* m, const QposLayout& layout, const Motion& motion, const Stage1Config& c,
                  ViolationLog& log);
void check_root(const Motion& motion, const Stage1Config& c, ViolationLog& log);
void check_floor(const mjModel* m, const FrameKinematics& k, const ContactLayout& contacts, const Stage1Config& c,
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
/// Static contact for φ: the flags, or height alone with hysteresis.
GroupFlags static_contacts(const Motion& motion, const GroupMotion& g, const Stage1Config& c);
/// φ in cm/s: mean foot speed (its points' mean horizontal speed) over the (foot, frame) pairs where both
/// groups of the foot are in static contact; 0 when there are none.
double foot_skate_cm_s(const GroupMotion& g, const GroupFlags& in_contact);

}  // namespace han::validator::stage1
