// Stage 2: simulate, check the fall criterion every step, measure at the motion's frame rate.
#include "stage2_run.h"
#include "mujoco_env.h"

#include <algorithm>
#include <cmath>

#include "stage2_metrics.h"

namespace han::validator {
namespace {

struct RootDeviation {
  double height = 0, orient = 0, horiz = 0;
};

RootDeviation root_deviation(const double* q, const double* q_ref) {
  RootDeviation r;
  r.height = std::abs(q[2] - q_ref[2]);
  r.horiz = std::hypot(q[0] - q_ref[0], q[1] - q_ref[1]);
  const double dot = q[3] * q_ref[3] + q[4] * q_ref[4] + q[5] * q_ref[5] + q[6] * q_ref[6];
  r.orient = 2.0 * std::acos(std::min(1.0, std::abs(dot)));
  return r;
}

std::string fall_reason(const RootDeviation& r, const FallCriterion& c) {
  if (r.height > c.max_height_dev_m) return "fall_height";
  if (r.orient > c.max_orient_dev_rad) return "fall_orientation";
  if (r.horiz > c.max_horiz_dev_m) return "fall_drift";
  return {};
}

// A MuJoCo warning raised during this run means the simulation is no longer trustworthy.
std::string new_warning(const mjData* d, const std::array<int, mjNWARNING>& before) {
  static const char* const kNames[mjNWARNING] = {"inertia", "contactfull", "cnstrfull", "vgeomfull",
                                                 "badqpos", "badqvel",     "badqacc",   "badctrl"};
  for (int w = 0; w < mjNWARNING; ++w) {
    if (w == mjWARN_VGEOMFULL) continue;
    if (d->warning[w].number != before[w]) return std::string("unstable_") + kNames[w];
  }
  return {};
}

// The run's own model: the controller's joint damping is written into dof_damping each step.
std::unique_ptr<mjModel, ModelDeleter> copy_model(const mjModel* m) {
  return std::unique_ptr<mjModel, ModelDeleter>(mj_copyModel(nullptr, m));
}

class Simulation {
 public:
  Simulation(const Robot& robot, const mjModel* m, const TrackingReference& ref, TrackingController& ctl,
             const FallCriterion& fall, double fps, Stage2Inputs* record,
             const std::function<void(double, double)>& progress)
      : record_(record), progress_(progress), robot_(robot), model_(copy_model(m)), m_(model_.get()), ref_(ref), ctl_(ctl), fall_(fall),
        d_(make_data(m_)), metrics_(robot, m_, ref, fps, d_.get()),
        base_damping_(m->dof_damping, m->dof_damping + m->nv) {
    for (int a = 0; a < m_->nu; ++a) {
      const bool joint = m_->actuator_trntype[a] == mjTRN_JOINT;
      actuator_dof_.push_back(joint ? m_->jnt_dofadr[m_->actuator_trnid[2 * a]] : -1);
    }
  }

  Stage2Result run() {
    start();
    const int last = ref_.samples() - 1;
    const int report_every = std::max(1, static_cast<int>(std::lround(1.0 / ref_.dt)));
    int step = 0;
    for (; step <= last; ++step) {
      if (progress_ && step % report_every == 0 && step < last) progress_(step * ref_.dt, last * ref_.dt);
      mj_step1(m_, d_.get());
      const RootDeviation dev = root_deviation(d_->qpos + root_qadr_, ref_.qpos_at(step) + root_qadr_);
      if (std::string why = fall_reason(dev, fall_); !why.empty()) {
        res_.fall_reason = why;
        break;
      }
      metrics_.observe(d_.get(), step, out_, dev.height, dev.orient, dev.horiz);
      if (step == last) break;
      ctl_.compute(m_, d_.get(), step, out_);
      apply(out_);
      metrics_.command(out_);
      if (record_ != nullptr) record_step();
      mj_step2(m_, d_.get());
      if (record_ != nullptr) record_end();
      metrics_.received(d_.get(), out_);
      if (std::string why = new_warning(d_.get(), warnings_); !why.empty()) {
        res_.fall_reason = why;
        ++step;
        break;
      }
    }
    res_.survived = res_.fall_reason.empty();
    res_.tracked_s = res_.survived ? last * ref_.dt : step * ref_.dt;
    res_.duration_s = last * ref_.dt;
    res_.sim_seconds = step * ref_.dt;
    if (progress_) progress_(res_.sim_seconds, res_.duration_s);
    metrics_.finish(res_);
    return std::move(res_);
  }

 private:
  void start() {
    const int jnt = m_->body_jntadr[robot_.root_body_id];
    root_qadr_ = m_->jnt_qposadr[jnt];
    root_body_ = robot_.root_body_id;
    mj_resetData(m_, d_.get());
    ctl_.reset(m_, ref_, d_.get());  // d_ as the controller's scratch, reset again below
    mj_resetData(m_, d_.get());
    mju_copy(d_->qpos, ref_.qpos_at(0), m_->nq);
    mju_copy(d_->qvel, ref_.start_qvel(), m_->nv);
    for (int w = 0; w < mjNWARNING; ++w) warnings_[w] = d_->warning[w].number;
    if (record_ != nullptr) {
      *record_ = Stage2Inputs{};
      record_->nq = m_->nq;
      record_->nv = m_->nv;
      record_->nu = m_->nu;
      record_->root_body = root_body_;
      record_->qpos0.assign(d_->qpos, d_->qpos + m_->nq);
      record_->qvel0.assign(d_->qvel, d_->qvel + m_->nv);
    }
  }

  // The state the last mj_step2 left (the next mj_step1 normalises the root quaternion in place, which a
  // replay's last mj_step does not reach).
  void record_end() {
    record_->qpos_end.assign(d_->qpos, d_->qpos + m_->nq);
    record_->qvel_end.assign(d_->qvel, d_->qvel + m_->nv);
  }

  // What apply() left for mj_step2: everything of the step's inputs that is not the state itself.
  void record_step() {
    record_->ctrl.insert(record_->ctrl.end(), d_->ctrl, d_->ctrl + m_->nu);
    record_->dof_damping.insert(record_->dof_damping.end(), m_->dof_damping, m_->dof_damping + m_->nv);
    const double* xfrc = d_->xfrc_applied + 6 * root_body_;
    record_->xfrc_root.insert(record_->xfrc_root.end(), xfrc, xfrc + 6);
  }

  // Commands as given, the controller's damping on each actuated dof (qfrc_passive recomputed, so the
  // explicit and the implicit part of the damping agree); the assist force acts at the whole-body CoM, so
  // the root body (where xfrc_applied acts, at its own CoM) also gets the moment of that offset.
  void apply(const ControlOutput& out) {
    for (int a = 0; a < m_->nu; ++a) {
      const auto k = static_cast<std::size_t>(a);
      d_->ctrl[a] = out.torque[k];
      const int dof = actuator_dof_[k];
      if (dof >= 0) m_->dof_damping[dof] = base_damping_[static_cast<std::size_t>(dof)] + (out.joint_damping.empty() ? 0.0 : out.joint_damping[k]);
    }
    mj_passive(m_, d_.get());
    double* xfrc = d_->xfrc_applied + 6 * root_body_;
    double arm[3], moment[3];
    mju_sub3(arm, d_->subtree_com, d_->xipos + 3 * root_body_);
    mju_cross(moment, arm, out.assist_force.data());
    for (int k = 0; k < 3; ++k) {
      xfrc[k] = out.assist_force[k];
      xfrc[3 + k] = out.assist_torque[k] + moment[k];
    }
  }

  Stage2Inputs* record_;
  const std::function<void(double, double)>& progress_;
  const Robot& robot_;
  std::unique_ptr<mjModel, ModelDeleter> model_;
  mjModel* m_;
  const TrackingReference& ref_;
  TrackingController& ctl_;
  FallCriterion fall_;
  DataPtr d_;               ///< the simulated state; before start() resets it, the metrics' scratch
  Stage2Metrics metrics_;
  ControlOutput out_;
  Stage2Result res_;
  std::vector<double> base_damping_;   ///< the robot's own passive damping per dof
  std::vector<int> actuator_dof_;      ///< dof driven by each actuator, −1 for non-joint transmissions
  std::array<int, mjNWARNING> warnings_{};
  int root_qadr_ = 0, root_body_ = 0;
};

}  // namespace

Result<Stage2Result> run_stage2(const Robot& robot, const mjModel* m, const TrackingReference& ref,
                                TrackingController& controller, const FallCriterion& fall, double fps,
                                Stage2Inputs* record, const std::function<void(double, double)>& progress) {
  if (ref.samples() < 2 || ref.nq != m->nq || ref.nv != m->nv) {
    return make_error("reference_invalid", "reference does not match the model", "reference");
  }
  return guarded_mujoco("simulation_failed", "stage2", [&]() -> Result<Stage2Result> {
    Simulation sim(robot, m, ref, controller, fall, fps, record, progress);
    return sim.run();
  });
}

Status replay_stage2_inputs(mjModel* m, mjData* d, const Stage2Inputs& in) {
  const auto steps = static_cast<std::size_t>(in.steps());
  const bool sizes = m->nq == in.nq && m->nv == in.nv && m->nu == in.nu && in.root_body >= 0 &&
                     in.root_body < m->nbody && in.qpos0.size() == static_cast<std::size_t>(in.nq) &&
                     in.qvel0.size() == static_cast<std::size_t>(in.nv) &&
                     in.dof_damping.size() == steps * static_cast<std::size_t>(in.nv) &&
                     in.xfrc_root.size() == steps * 6;
  if (!sizes) return make_error("replay_mismatch", "recorded inputs do not match the model", "inputs");
  mj_resetData(m, d);
  mju_copy(d->qpos, in.qpos0.data(), in.nq);
  mju_copy(d->qvel, in.qvel0.data(), in.nv);
  double* xfrc = d->xfrc_applied + 6 * in.root_body;
  for (std::size_t s = 0; s < steps; ++s) {
    mju_copy(d->ctrl, in.ctrl.data() + s * static_cast<std::size_t>(in.nu), in.nu);
    mju_copy(m->dof_damping, in.dof_damping.data() + s * static_cast<std::size_t>(in.nv), in.nv);
    mju_copy(xfrc, in.xfrc_root.data() + 6 * s, 6);
    mj_step(m, d);
  }
  return Unit{};
}

}  // namespace han::validator
