// Stage-2 measurements: per-frame errors at the motion's frame rate, assist and received-torque
// statistics per step, and the summary metrics (μ, world MPJPE, E_vel, E_acc, simulated foot skate).
// Internal.
#pragma once

#include <array>
#include <vector>

#include <mujoco/mujoco.h>

#include "han/validator/controller.h"
#include "han/validator/robot.h"
#include "han/validator/stage2.h"

namespace han::validator {

class Stage2Metrics {
 public:
  /// Computes the reference's body positions at each evaluated frame with the kinematics of `scratch`
  /// (an mjData of `m`, left in an arbitrary state).
  Stage2Metrics(const Robot& robot, const mjModel* m, const TrackingReference& ref, double fps, mjData* scratch);
  /// The state in `d` at control step `step` (kinematics computed); `last` is the command in force.
  void observe(const mjData* d, int step, const ControlOutput& last, double height_dev, double orient_dev,
               double horiz_dev);
  /// A command about to be applied for one step (its assist).
  void command(const ControlOutput& out);
  /// After the step: the torque each joint received, out.torque − out.joint_damping·q̇ (end-of-step q̇).
  void received(const mjData* d, const ControlOutput& out);
  void finish(Stage2Result& res);

 private:
  struct Sample {
    std::vector<double> bodies;       ///< tracked bodies, world xyz
    std::array<double, 3> root{};
    std::array<std::array<double, 3>, 2> feet{};
  };
  Sample sample_of(const mjData* d) const;
  std::array<std::uint8_t, 2> sim_contacts(const mjData* d) const;

  const Robot& robot_;
  const mjModel* m_;
  const TrackingReference& ref_;
  double fps_;
  double weight_ = 1;                       ///< m·g
  std::array<int, 2> foot_body_{};
  std::vector<int> eval_steps_;
  std::vector<Sample> ref_samples_;
  std::vector<Sample> sim_samples_;
  std::vector<Stage2Frame> frames_;
  std::vector<std::vector<double>> torques_;
  std::vector<double> peak_ratio_;
  std::vector<double> last_received_;       ///< per profile joint, N·m
  double assist_sum_ = 0, assist_peak_ = 0;
  double excess_sum_ = 0, excess_peak_ = 0;
  long steps_ = 0, torque_steps_ = 0, excess_steps_ = 0;
};

}  // namespace han::validator
