// ZMP preview control (Kajita et al., 2003, "Biped walking pattern generation by using preview control
// of zero-moment point"): the cart-table (linear inverted pendulum) model with the CoM jerk as input,
// an integral-of-error augmented LQ problem whose gains come from the discrete Riccati equation.
// Given the ZMP reference of a footstep plan it returns a CoM trajectory whose ZMP follows it.
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace han::validator::zoo {

class ZmpPreview {
 public:
  /// `dt` the control period, `com_height` the pendulum height, `preview_s` the look-ahead, `gravity` |g|
  /// of the robot's model (gravity_of).
  ZmpPreview(double dt, double com_height, double preview_s, double gravity);

  /// CoM positions (x, y) at every reference sample, starting at rest above `zmp_ref.front()`. The
  /// reference is held at its last value beyond its end for the look-ahead.
  std::vector<Eigen::Vector2d> com_trajectory(const std::vector<Eigen::Vector2d>& zmp_ref) const;

  /// The cart-table ZMP of a CoM state (position, acceleration).
  double zmp(double pos, double acc) const { return pos - height_ / gravity_ * acc; }

  double dt() const { return dt_; }

 private:
  double dt_;
  double height_;
  double gravity_;
  Eigen::Matrix3d A_;
  Eigen::Vector3d B_;
  Eigen::RowVector3d C_;
  double gi_ = 0;
  Eigen::RowVector3d gx_;
  std::vector<double> gd_;  ///< gd_[j] weights the reference j+1 samples ahead
};

}  // namespace han::validator::zoo
