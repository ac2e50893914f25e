// Stage 1 contacts: the flags, or inferred from sole height and speed with hysteresis; foot skate φ.
#include <algorithm>
#include <cmath>

#include "stage1_internal.h"

namespace han::validator::stage1 {
namespace {

GroupFlags from_flags(const Motion& motion) {
  GroupFlags out(motion.frames.size());
  for (std::size_t i = 0; i < motion.frames.size(); ++i) out[i] = *motion.frames[i].contacts;
  return out;
}

// Schmitt trigger per group: on below (h_on, v_on), off above (h_off, v_off).
GroupFlags hysteresis(const GroupMotion& g, double h_on, double h_off, double v_on, double v_off) {
  GroupFlags out(g.height.size());
  std::array<bool, kContactGroups> on{};
  for (std::size_t i = 0; i < g.height.size(); ++i)
    for (int c = 0; c < kContactGroups; ++c) {
      const double h = g.height[i][static_cast<std::size_t>(c)], v = g.speed[i][static_cast<std::size_t>(c)];
      bool& s = on[static_cast<std::size_t>(c)];
      s = s ? (h < h_off && v < v_off) : (h < h_on && v < v_on);
      out[i][static_cast<std::size_t>(c)] = s ? 1 : 0;
    }
  return out;
}

// A group stays set only where it is set in every frame within ±margin (runs touching the motion's ends
// are not eroded there: the reference may start or end planted).
GroupFlags erode(const GroupFlags& in, int margin) {
  if (margin <= 0) return in;
  const int n = static_cast<int>(in.size());
  GroupFlags out(in.size());
  for (std::size_t c = 0; c < kContactGroups; ++c) {
    int i = 0;
    while (i < n) {
      if (!in[static_cast<std::size_t>(i)][c]) {
        ++i;
        continue;
      }
      int end = i;  // the run is [i, end]
      while (end + 1 < n && in[static_cast<std::size_t>(end + 1)][c]) ++end;
      const int lo = i == 0 ? 0 : i + margin;
      const int hi = end == n - 1 ? end : end - margin;
      for (int k = lo; k <= hi; ++k) out[static_cast<std::size_t>(k)][c] = 1;
      i = end + 1;
    }
  }
  return out;
}

}  // namespace

GroupMotion group_motion(const FrameKinematics& k, const ContactLayout& contacts, double fps) {
  GroupMotion g;
  const auto n = static_cast<std::size_t>(k.frames);
  g.height.resize(n);
  g.speed.resize(n);
  g.points.resize(n);
  for (int f = 0; f < k.frames; ++f) {
    const int a = f > 0 ? f - 1 : f, b = f + 1 < k.frames ? f + 1 : f;
    const double dt = (b - a) / fps;
    for (int c = 0; c < kContactGroups; ++c) {
      const auto& pts = contacts.group_points[static_cast<std::size_t>(c)];
      double lo = INFINITY, speed = 0;
      for (int p : pts) {
        lo = std::min(lo, k.sole_at(f, p)[2]);
        const double* pa = k.sole_at(a, p);
        const double* pb = k.sole_at(b, p);
        speed += dt > 0 ? std::hypot(pb[0] - pa[0], pb[1] - pa[1]) / dt : 0.0;
      }
      g.height[static_cast<std::size_t>(f)][static_cast<std::size_t>(c)] = lo;
      g.speed[static_cast<std::size_t>(f)][static_cast<std::size_t>(c)] = pts.empty() ? 0.0 : speed / pts.size();
      g.points[static_cast<std::size_t>(f)][static_cast<std::size_t>(c)] = static_cast<int>(pts.size());
    }
  }
  return g;
}

GroupFlags dynamic_contacts(const Motion& motion, const GroupMotion& g, const Stage1Config& c) {
  if (!motion.has_contacts())
    return hysteresis(g, c.contact_height_on_m, c.contact_height_off_m, c.contact_speed_on_m_s, c.contact_speed_off_m_s);
  GroupFlags f = from_flags(motion);
  for (std::size_t i = 0; i < f.size(); ++i)
    for (std::size_t k = 0; k < kContactGroups; ++k)
      if (g.height[i][k] > c.contact_flag_max_height_m) f[i][k] = 0;
  return f;
}

GroupFlags static_contacts(const Motion& motion, const GroupMotion& g, const Stage1Config& c) {
  if (motion.has_contacts()) return from_flags(motion);
  return erode(hysteresis(g, c.static_contact_height_on_m, c.static_contact_height_off_m, INFINITY, INFINITY),
               static_cast<int>(std::lround(c.static_contact_margin_s * motion.fps)));
}

namespace {

// The foot's speed in frame i: its heel and toe groups' speeds weighted by their point counts.
double foot_speed(const GroupMotion& g, std::size_t i, std::size_t heel) {
  const std::size_t toe = heel + 1;
  const double np = g.points[i][heel] + g.points[i][toe];
  return np > 0 ? (g.speed[i][heel] * g.points[i][heel] + g.speed[i][toe] * g.points[i][toe]) / np : 0.0;
}

// Sum over frames [lo, hi] (one static contact of one foot) of the median foot speed over ±half frames
// clipped to the contact.
double contact_core_sum(const GroupMotion& g, std::size_t heel, std::size_t lo, std::size_t hi, std::size_t half) {
  double sum = 0;
  std::vector<double> v;
  for (std::size_t k = lo; k <= hi; ++k) {
    v.clear();
    for (std::size_t j = k > lo + half ? k - half : lo; j <= std::min(hi, k + half); ++j) v.push_back(foot_speed(g, j, heel));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    sum += v[v.size() / 2];
  }
  return sum;
}

}  // namespace

double foot_skate_cm_s(const GroupMotion& g, const GroupFlags& in_contact, int median_half_frames) {
  const auto half = static_cast<std::size_t>(std::max(0, median_half_frames));
  const std::size_t n = in_contact.size();
  double sum = 0;
  std::size_t frames = 0;
  for (std::size_t heel : {std::size_t{kLeftHeel}, std::size_t{kRightHeel}}) {
    auto planted = [&](std::size_t i) { return in_contact[i][heel] && in_contact[i][heel + 1]; };
    for (std::size_t i = 0; i < n;) {
      if (!planted(i)) {
        ++i;
        continue;
      }
      std::size_t end = i;  // the contact is [i, end]
      while (end + 1 < n && planted(end + 1)) ++end;
      sum += contact_core_sum(g, heel, i, end, half);
      frames += end - i + 1;
      i = end + 1;
    }
  }
  return frames > 0 ? 100.0 * sum / static_cast<double>(frames) : 0.0;
}

}  // namespace han::validator::stage1
