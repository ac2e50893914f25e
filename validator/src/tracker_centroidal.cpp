#include "tracker_centroidal.h"

#include <cmath>
#include <vector>

namespace han::validator {
namespace {

// World velocity of body b's CoM: MuJoCo's cvel is the spatial velocity about the subtree CoM of the
// body's root.
void body_com_velocity(const mjModel* m, const mjData* d, int b, double v[3]) {
  const double* cv = d->cvel + 6 * b;
  double r[3];
  mju_sub3(r, d->xipos + 3 * b, d->subtree_com + 3 * m->body_rootid[b]);
  mju_cross(v, cv, r);
  mju_addTo3(v, cv + 3);
}

// R·diag(i)·Rᵀ for a body's principal inertia i and its inertia frame R (row-major).
void world_inertia(const double* rot, const double* diag, double out[9]) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      out[3 * r + c] = rot[3 * r] * diag[0] * rot[3 * c] + rot[3 * r + 1] * diag[1] * rot[3 * c + 1] +
                       rot[3 * r + 2] * diag[2] * rot[3 * c + 2];
    }
  }
}

// x = A⁻¹ b for a symmetric positive definite 3×3 A (adjugate; the whole-body inertia is well conditioned).
void solve3(const double a[9], const double b[3], double x[3]) {
  const double c00 = a[4] * a[8] - a[5] * a[7], c01 = a[5] * a[6] - a[3] * a[8], c02 = a[3] * a[7] - a[4] * a[6];
  const double det = a[0] * c00 + a[1] * c01 + a[2] * c02;
  if (!(std::abs(det) > 0)) {
    mju_zero3(x);
    return;
  }
  const double inv[9] = {c00, a[2] * a[7] - a[1] * a[8], a[1] * a[5] - a[2] * a[4],
                         c01, a[0] * a[8] - a[2] * a[6], a[2] * a[3] - a[0] * a[5],
                         c02, a[1] * a[6] - a[0] * a[7], a[0] * a[4] - a[1] * a[3]};
  mju_mulMatVec(x, inv, b, 3, 3);
  mju_scl3(x, x, 1.0 / det);
}

}  // namespace

Centroidal centroidal_state(const mjModel* m, const mjData* d) {
  Centroidal c;
  mju_copy3(c.com.data(), d->subtree_com);
  // Each body's CoM velocity once (the momentum below needs them again, relative to the CoM velocity).
  constexpr int kStackBodies = 64;
  double stack_v[3 * kStackBodies];
  std::vector<double> heap_v;
  double* vel = stack_v;
  if (m->nbody > kStackBodies) {
    heap_v.resize(3 * static_cast<std::size_t>(m->nbody));
    vel = heap_v.data();
  }
  for (int b = 1; b < m->nbody; ++b) {
    double* v = vel + 3 * b;
    body_com_velocity(m, d, b, v);
    mju_addToScl3(c.com_vel.data(), v, m->body_mass[b]);
    c.mass += m->body_mass[b];
  }
  if (c.mass > 0) mju_scl3(c.com_vel.data(), c.com_vel.data(), 1.0 / c.mass);
  double momentum[3] = {0, 0, 0};
  for (int b = 1; b < m->nbody; ++b) {
    const double mb = m->body_mass[b];
    double r[3], u[3], ib[9], l[3];
    mju_sub3(r, d->xipos + 3 * b, c.com.data());
    mju_sub3(u, vel + 3 * b, c.com_vel.data());
    world_inertia(d->ximat + 9 * b, m->body_inertia + 3 * b, ib);
    mju_cross(l, r, u);
    mju_addToScl3(momentum, l, mb);
    mju_mulMatVec(l, ib, d->cvel + 6 * b, 3, 3);
    mju_addTo3(momentum, l);
    const double rr = mju_dot3(r, r);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) c.inertia[3 * i + j] += ib[3 * i + j] + mb * ((i == j ? rr : 0.0) - r[i] * r[j]);
    }
  }
  solve3(c.inertia.data(), momentum, c.ang_vel.data());
  return c;
}

}  // namespace han::validator
