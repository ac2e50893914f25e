#include "tracking_reference.h"
#include "mujoco_env.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <vector>

#include "contact_dynamics.h"
#include "resample.h"
#include "tracker_centroidal.h"
#include "tracker_smooth.h"

namespace han::validator {
namespace {

// The most the reference is shifted to put a planted sole on the floor (the dip real feet show, SPEC
// §5.1). Not stage 1's floor tolerance: that one is set from the deepest real dips and would let the
// shift lower a floating reference by its whole tolerance.
constexpr double kMaxGroundShiftM = 0.05;

// Stage 1's contact groups at time t (its series is sampled uniformly from t = 0).
std::array<std::uint8_t, 4> contacts_at(const Stage1Series& s, double t) {
  if (s.contacts.empty()) return {0, 0, 0, 0};
  const double step = s.time_s.size() > 1 ? s.time_s[1] - s.time_s[0] : 1.0;
  const long i = std::lround(t / step);
  return s.contacts[static_cast<std::size_t>(std::clamp<long>(i, 0, static_cast<long>(s.contacts.size()) - 1))];
}

// The rows strictly between consecutive knots of each samples × cols[i] array, linear between the knots'
// rows (w = (k − a)/(b − a), the same arithmetic whoever calls it).
void interpolate_between(const std::vector<int>& knots, std::initializer_list<std::vector<double>*> arrays,
                         std::initializer_list<int> cols) {
  for (std::size_t i = 1; i < knots.size(); ++i) {
    const int a = knots[i - 1], b = knots[i];
    for (int k = a + 1; k < b; ++k) {
      const double w = static_cast<double>(k - a) / (b - a);
      auto c = cols.begin();
      for (std::vector<double>* rows : arrays) {
        const auto n = static_cast<std::size_t>(*c++);
        double* out = rows->data() + static_cast<std::size_t>(k) * n;
        const double* lo = rows->data() + static_cast<std::size_t>(a) * n;
        const double* hi = rows->data() + static_cast<std::size_t>(b) * n;
        for (std::size_t j = 0; j < n; ++j) out[j] = (1 - w) * lo[j] + w * hi[j];
      }
    }
  }
}

// Real references hover 5–20 mm above the floor or dip into it while a foot is planted. Tracking that
// height literally makes the assist hold the robot up to a flawed reference, so the reference is
// shifted vertically to put its lowest planted sole on the floor: at each knot where stage 1 sees a
// contact, clamped to ±max_shift_m (a deeper dip is stage 1's floor-penetration violation, not something
// to repair), linear between those knots and through flight phases, then averaged over ±window samples.
// Solved at the dynamics' knots, not every sample: its kinematics at every 2-ms sample was the largest
// cost left outside mj_step, and the average over ±window samples (several strides) smooths the lines.
void ground_reference(const mjModel* m, const ContactLayout& cl, int root_z_adr, double max_shift_m, int window,
                      const std::vector<int>& knots, TrackingReference& ref, mjData* d) {
  const int n = ref.samples();
  std::vector<double> shift(static_cast<std::size_t>(n), 0.0);
  std::vector<int> known;
  for (int k : knots) {
    const auto& flags = ref.contacts[static_cast<std::size_t>(k)];
    double low = 1e300;
    mju_copy(d->qpos, ref.qpos_at(k), m->nq);
    mj_kinematics(m, d);
    for (int g = 0; g < kContactGroups; ++g) {
      if (flags[static_cast<std::size_t>(g)] == 0) continue;
      for (int p : cl.group_points[static_cast<std::size_t>(g)]) {
        low = std::min(low, contact_world_sole(d, cl.points[static_cast<std::size_t>(p)])[2]);
      }
    }
    if (low < 1e299) {
      shift[static_cast<std::size_t>(k)] = std::clamp(-low, -max_shift_m, max_shift_m);
      known.push_back(k);
    }
  }
  if (known.empty()) return;
  for (int k = 0; k < known.front(); ++k) shift[static_cast<std::size_t>(k)] = shift[static_cast<std::size_t>(known.front())];
  for (int k = known.back() + 1; k < n; ++k) shift[static_cast<std::size_t>(k)] = shift[static_cast<std::size_t>(known.back())];
  interpolate_between(known, {&shift}, {1});
  moving_average_rows(shift, 1, window);
  for (int k = 0; k < n; ++k) ref.qpos[static_cast<std::size_t>(k) * m->nq + root_z_adr] += shift[static_cast<std::size_t>(k)];
}

// The residual base wrench of the inverse dynamics (force at the root origin, torque in the root frame:
// the free joint's generalized force) as a world force at the whole-body CoM and a world torque, the form
// the root assist applies. `d` holds the kinematics of the solved state.
void residual_at_com(const mjData* d, int root_body, const std::array<double, 6>& r, double* out) {
  double torque[3], arm[3], moment[3];
  mju_mulMatVec(torque, d->xmat + 9 * root_body, r.data() + 3, 3, 3);
  mju_sub3(arm, d->subtree_com, d->xpos + 3 * root_body);
  mju_cross(moment, arm, r.data());
  mju_copy3(out, r.data());
  mju_sub3(out + 3, torque, moment);
}

// The whole-body CoM, its velocity and the composite-inertia-averaged ω of the state whose kinematics,
// CoM positions and CoM velocities `d` holds.
void store_centroidal(const mjModel* m, const mjData* d, int k, TrackingReference& ref) {
  const Centroidal c = centroidal_state(m, d);
  mju_copy3(ref.com.data() + 3 * k, c.com.data());
  mju_copy3(ref.com_vel.data() + 3 * k, c.com_vel.data());
  mju_copy3(ref.ang_vel.data() + 3 * k, c.ang_vel.data());
}

// The samples where the inverse dynamics is solved: every `stride`-th, the last, and both sides of every
// change of the reference contacts (the contact forces, hence the feedforward and the residual, jump
// there: a line across a change would blend two contact states). Ascending; all samples when stride is 1.
std::vector<int> dynamics_knots(const TrackingReference& ref, int stride) {
  const int n = ref.samples();
  std::vector<int> knots;
  for (int k = 0; k < n; ++k) {
    const auto& c = ref.contacts[static_cast<std::size_t>(k)];
    const bool changes = (k > 0 && ref.contacts[static_cast<std::size_t>(k - 1)] != c) ||
                         (k + 1 < n && ref.contacts[static_cast<std::size_t>(k + 1)] != c);
    if (k % stride == 0 || k == n - 1 || changes) knots.push_back(k);
  }
  return knots;
}

// At each knot: feedforward torques and the residual wrench from the contact-consistent inverse dynamics,
// and the centroidal state, read from the kinematics the solve leaves in `d` (mj_kinematics, mj_comPos and
// mj_comVel of the same qpos and qvel: one pass of them per knot instead of two). Between knots, linear:
// the accelerations the solve reads are averaged over ±reference_smoothing_s, so they change little over
// a stride, and the solve is most of the gate's cost outside mj_step (docs/validator.md, Speed).
void fill_dynamics(const Robot& robot, const mjModel* m, const QposLayout& layout, const ContactLayout& cl,
                   const Stage1Config& s1, const std::vector<int>& knots, TrackingReference& ref, mjData* d) {
  ContactDynamics dyn(m, layout, s1.dynamics);
  ref.feedforward.assign(static_cast<std::size_t>(ref.samples()) * m->nu, 0.0);
  ref.residual.assign(static_cast<std::size_t>(ref.samples()) * 6, 0.0);
  ref.com.resize(static_cast<std::size_t>(ref.samples()) * 3);
  ref.com_vel.resize(ref.com.size());
  ref.ang_vel.resize(ref.com.size());
  std::vector<ContactPoint> active;
  for (int k : knots) {
    active.clear();
    const auto& flags = ref.contacts[static_cast<std::size_t>(k)];
    for (int g = 0; g < kContactGroups; ++g) {
      if (flags[static_cast<std::size_t>(g)] == 0) continue;
      for (int p : cl.group_points[static_cast<std::size_t>(g)]) active.push_back(cl.points[static_cast<std::size_t>(p)]);
    }
    const ContactDynamicsResult& r = dyn.solve(d, ref.qpos_at(k), ref.qvel_at(k), ref.qacc_at(k), active);
    double* ff = ref.feedforward.data() + static_cast<std::size_t>(k) * m->nu;
    for (std::size_t j = 0; j < r.joint_torque.size(); ++j) ff[robot.actuator_ids[j]] = r.joint_torque[j];
    residual_at_com(d, robot.root_body_id, r.residual, ref.residual.data() + static_cast<std::size_t>(k) * 6);
    store_centroidal(m, d, k, ref);
  }
  interpolate_between(knots, {&ref.feedforward, &ref.residual, &ref.com, &ref.com_vel, &ref.ang_vel},
                      {m->nu, 6, 3, 3, 3});
}

}  // namespace

Result<TrackingReference> build_tracking_reference(const Robot& robot, const mjModel* m, const Motion& motion,
                                                   const Stage1Result& stage1, const Stage1Config& s1config,
                                                   double accel_smoothing_s, int dynamics_stride, mjData* scratch) {
  auto layout = qpos_layout(robot);
  if (!layout) return layout.error();
  auto traj = resample(motion, *layout, m, 1.0 / m->opt.timestep);
  if (!traj) return traj.error();
  auto cl = contact_layout(robot);
  if (!cl) return cl.error();
  TrackingReference ref;
  ref.dt = m->opt.timestep;
  ref.nq = m->nq;
  ref.nv = m->nv;
  ref.nu = m->nu;
  ref.qpos = std::move(traj->qpos);
  ref.qvel = std::move(traj->qvel);
  ref.qacc = std::move(traj->qacc);
  for (int k = 0; k < ref.samples(); ++k) ref.contacts.push_back(contacts_at(stage1.series, k * ref.dt));
  DataPtr own;
  mjData* d = scratch != nullptr ? scratch : (own = make_data(m)).get();
  const std::vector<int> knots = dynamics_knots(ref, std::max(1, dynamics_stride));
  ground_reference(m, *cl, layout->root_qpos_adr + 2, kMaxGroundShiftM, static_cast<int>(std::lround(0.05 / ref.dt)),
                   knots, ref, d);
  const int smoothing_half = static_cast<int>(std::lround(accel_smoothing_s / ref.dt));
  // The start velocity: the same window the accelerations are averaged over, one-sided at the start.
  if (smoothing_half > 0) ref.qvel_start = mean_of_first_rows(ref.qvel, ref.nv, smoothing_half + 1);
  moving_average_rows(ref.qacc, ref.nv, smoothing_half);
  fill_dynamics(robot, m, *layout, *cl, s1config, knots, ref, d);
  return ref;
}

}  // namespace han::validator
