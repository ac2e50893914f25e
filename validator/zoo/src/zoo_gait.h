// A footstep plan: alternating double- and single-support phases, the ZMP reference they imply (on the
// stance foot's support centre in single support, moving smoothly between feet in double support) and
// the swing-foot trajectory (minimum-jerk in the plane, a C2 bump of `clearance` in height).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Dense>

#include "zoo_body.h"

namespace han::validator::zoo {

struct GaitTiming {
  double single_s = 0.5;       ///< single support (swing) time
  double double_s = 0.15;      ///< double support between steps
  double first_shift_s = 0.6;  ///< double support before the first step
  double last_shift_s = 0.6;   ///< double support after the last step (ZMP back to the centre)
  double clearance_m = 0.06;   ///< swing-foot apex above the floor
  /// Heel raised (foot pitched about its toe contacts) at the end of the double support before a step
  /// whose swing foot trails the stance foot; the swing returns the foot flat. 0 keeps feet flat.
  double toe_off_rad = 0.0;
};

struct GaitSample {
  std::array<FootPlacement, 2> feet;
  std::array<double, 2> lift{0, 0};       ///< height of each foot above its floor pose
  std::array<double, 2> pitch{0, 0};      ///< heel-up pitch about the toe contacts (rad)
  std::array<bool, 2> heel{true, true};   ///< heel contacts on the floor
  std::array<bool, 2> toe{true, true};    ///< toe contacts on the floor
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
};

class GaitPlan {
 public:
  /// Both feet at `start`, standing until `start_s`.
  GaitPlan(const ZooBody& body, std::array<FootPlacement, 2> start, double start_s, GaitTiming timing);

  /// Shifts the ZMP onto the other foot, then swings `foot` to `to`.
  void step(int foot, const FootPlacement& to);
  /// Shifts the ZMP back between the feet and stands until `end_s`.
  void finish(double end_s);

  /// Time at which the phases added so far end.
  double end() const { return phases_.empty() ? 0.0 : phases_.back().t1; }
  /// Where the feet are now (after the phases added so far).
  const std::array<FootPlacement, 2>& feet() const { return feet_; }
  const GaitTiming& timing() const { return timing_; }
  int steps() const { return steps_; }

  GaitSample at(double t) const;

 private:
  struct Phase {
    double t0 = 0, t1 = 0;
    int swing = -1;  ///< −1: both feet down
    int toe_off = -1;       ///< in double support: the foot raising its heel
    double swing_pitch = 0;  ///< in single support: the swing foot's pitch at lift-off
    std::array<FootPlacement, 2> from, to;
    Eigen::Vector2d zmp_from, zmp_to;
  };
  Phase& add(double duration, int swing, const FootPlacement& swing_to, const Eigen::Vector2d& zmp_to);
  Eigen::Vector2d centre() const;

  const ZooBody& body_;
  GaitTiming timing_;
  std::vector<Phase> phases_;
  std::array<FootPlacement, 2> feet_;
  Eigen::Vector2d zmp_;
  int steps_ = 0;
};

}  // namespace han::validator::zoo
