// Support points on bodies other than the feet: the lowest point of each collision geom near the floor.
#include <cmath>

#include "contacts.h"

namespace han::validator {
namespace {

// Lowest world point of geom g (world z up), false for shapes not handled.
bool lowest_point(const mjModel* m, const mjData* d, int g, double p[3]) {
  const double* c = d->geom_xpos + 3 * g;
  const double* R = d->geom_xmat + 9 * g;  // row-major: column i is R[i], R[3+i], R[6+i]
  const double* size = m->geom_size + 3 * g;
  for (int i = 0; i < 3; ++i) p[i] = c[i];
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE:
      p[2] -= size[0];
      return true;
    case mjGEOM_CAPSULE:
    case mjGEOM_CYLINDER: {
      const double az = R[8];  // world z of the geom's axis
      const double s = az > 0 ? -1.0 : 1.0;
      for (int i = 0; i < 3; ++i) p[i] += s * size[1] * R[3 * i + 2];
      if (m->geom_type[g] == mjGEOM_CAPSULE) {
        p[2] -= size[0];
        return true;
      }
      // Cylinder: the rim point of the lower disc furthest down, along −(ẑ − (ẑ·a)a).
      double u[3] = {-az * R[2], -az * R[5], 1.0 - az * R[8]};
      const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      if (n > 1e-9)
        for (int i = 0; i < 3; ++i) p[i] -= size[0] * u[i] / n;
      return true;
    }
    case mjGEOM_BOX:
      for (int k = 0; k < 3; ++k) {
        const double s = R[6 + k] > 0 ? -1.0 : 1.0;
        for (int i = 0; i < 3; ++i) p[i] += s * size[k] * R[3 * i + k];
      }
      return true;
    default:
      return false;
  }
}

}  // namespace

void body_support_points(const mjModel* m, const mjData* d, const std::vector<std::uint8_t>& excluded,
                         double max_height, std::vector<ContactPoint>& out) {
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (b <= 0 || (static_cast<std::size_t>(b) < excluded.size() && excluded[static_cast<std::size_t>(b)])) continue;
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
    double p[3];
    if (!lowest_point(m, d, g, p) || p[2] >= max_height) continue;
    // Body-fixed coordinates: local = Rᵀ (p − x).
    const double* x = d->xpos + 3 * b;
    const double* R = d->xmat + 9 * b;
    const double v[3] = {p[0] - x[0], p[1] - x[1], p[2] - x[2]};
    ContactPoint cp;
    cp.body = b;
    for (int k = 0; k < 3; ++k) cp.local[static_cast<std::size_t>(k)] = R[k] * v[0] + R[3 + k] * v[1] + R[6 + k] * v[2];
    cp.group = kBodySupport;
    out.push_back(cp);
  }
}

}  // namespace han::validator
