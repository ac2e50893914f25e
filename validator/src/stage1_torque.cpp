// Stage 1's torque rule (SPEC §5.1: "the joint torques it implies, against the robot's torque limits (peak
// saturation per joint)"): per joint, the ratio |τ| / limit of the contact-consistent inverse dynamics'
// torque, averaged over windows of torque_window_s. A motor can exceed its rated peak for a moment (and a
// capture's noisy frame reads as such), not deliver several times it on average for a quarter second.
// A mean, not a held level: a time-warped oscillation crosses zero torque every half period.
#include <algorithm>
#include <cmath>

#include "stage1_internal.h"

namespace han::validator::stage1 {
void check_torques(const Robot& robot, const Stage1Series& s, double rate_hz, const Stage1Config& c,
                   ViolationLog& log) {
  const std::size_t nj = robot.profile.torque_limits.size();
  const std::size_t n = s.time_s.size();
  if (nj == 0 || n == 0 || s.joint_torque.size() < n * nj || s.frame.size() < n) return;
  std::vector<double> ratio(n * nj, 0.0);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = 0; j < nj; ++j) {
      const double lim = robot.profile.torque_limits[j];
      if (lim > 0) ratio[k * nj + j] = std::abs(s.joint_torque[k * nj + j]) / lim;
    }
  // Non-finite torques (a non-finite frame, reported as such by the kinematic checks) break the rule once,
  // not once per joint.
  const auto bad = std::find_if(ratio.begin(), ratio.end(), [](double v) { return !std::isfinite(v); });
  if (bad != ratio.end()) {
    const auto k = static_cast<std::size_t>(bad - ratio.begin()) / nj;
    log.check("torque_window", -1, s.frame[k], NAN, c.max_window_torque_ratio,
              "the inverse dynamics' joint torques are not finite", 1);
    return;
  }
  const int w = std::max(1, static_cast<int>(std::lround(c.torque_window_s * rate_hz)));
  for (std::size_t j = 0; j < nj; ++j) {
    const auto [value, sample] = window_mean_peak(ratio, nj, j, w);
    int over = 0;
    for (std::size_t k = 0; k < n; ++k) over += exceeds(ratio[k * nj + j], c.max_window_torque_ratio) ? 1 : 0;
    // The reason names the motion frame where the worst window starts, not the inverse-dynamics sample
    // (they differ when id_rate_hz resamples).
    log.check("torque_window", static_cast<int>(j), s.frame[static_cast<std::size_t>(sample)], value, c.max_window_torque_ratio,
              robot.profile.joints[j] + " mean |τ| / limit over the torque window (inverse dynamics)", over);
  }
}

}  // namespace han::validator::stage1
