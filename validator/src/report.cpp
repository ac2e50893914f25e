// --report: the per-frame series as CSV and as stacked SVG polylines.
#include "han/validator/report.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace han::validator {
namespace {

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// Stage 1's series is at the motion's frames, like stage 2's rows.
double residual_at(const GateResult& r, std::size_t k) {
  const auto& s = r.stage1.frame_residual_g;
  return s.empty() ? 0.0 : s[std::min(k, s.size() - 1)];
}

std::array<std::uint8_t, 4> ref_contacts_at(const GateResult& r, std::size_t k) {
  const auto& s = r.stage1.frame_contacts;
  return s.empty() ? std::array<std::uint8_t, 4>{} : s[std::min(k, s.size() - 1)];
}

struct Panel {
  const char* title;
  std::function<double(std::size_t)> value;
};

void polyline(std::ostringstream& o, const std::vector<double>& t, const std::vector<double>& y, double x0,
              double y0, double w, double h, double tmax) {
  double lo = *std::min_element(y.begin(), y.end()), hi = *std::max_element(y.begin(), y.end());
  if (hi - lo < 1e-12) hi = lo + 1;
  o << "<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"1.2\" points=\"";
  for (std::size_t i = 0; i < y.size(); ++i) {
    o << num(x0 + w * t[i] / tmax) << ',' << num(y0 + h - h * (y[i] - lo) / (hi - lo)) << ' ';
  }
  o << "\"/>\n<text x=\"" << x0 + w + 6 << "\" y=\"" << y0 + 10 << "\" font-size=\"10\">" << num(hi) << "</text>\n"
    << "<text x=\"" << x0 + w + 6 << "\" y=\"" << y0 + h << "\" font-size=\"10\">" << num(lo) << "</text>\n";
}

std::vector<Panel> panels_of(const GateResult& r) {
  const auto& fr = r.stage2.frames;
  return {{"MPJPE root-relative (mm)", [&fr](std::size_t k) { return fr[k].mpjpe_mm; }},
          {"MPJPE world (mm)", [&fr](std::size_t k) { return fr[k].world_mpjpe_mm; }},
          {"root height sim (m)", [&fr](std::size_t k) { return fr[k].root_height_m; }},
          {"root height deviation (m)", [&fr](std::size_t k) { return fr[k].height_dev_m; }},
          {"orientation deviation (rad)", [&fr](std::size_t k) { return fr[k].orient_dev_rad; }},
          {"sim foot contacts (L + 2R)",
           [&fr](std::size_t k) { return fr[k].sim_contact[0] + 2.0 * fr[k].sim_contact[1]; }},
          {"stage-1 residual (m·g)", [&r](std::size_t k) { return residual_at(r, k); }},
          {"assist force (m·g)", [&fr](std::size_t k) { return fr[k].assist_force_g; }},
          {"max torque / limit", [&fr](std::size_t k) { return fr[k].max_torque_ratio; }}};
}

}  // namespace

std::string series_csv(const GateResult& r, const std::vector<std::string>& joint_names) {
  std::ostringstream o;
  o << "t,mpjpe_mm,world_mpjpe_mm,root_height_m,ref_root_height_m,height_dev_m,orient_dev_rad,horiz_dev_m,"
       "ref_contact_lh,ref_contact_lt,ref_contact_rh,ref_contact_rt,sim_contact_l,sim_contact_r,residual_g,"
       "assist_force_g,assist_torque_g,max_torque_ratio";
  for (const auto& j : joint_names) o << ",tau_" << j;
  o << '\n';
  const auto& frames = r.stage2.frames;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Stage2Frame& f = frames[k];
    const auto rc = ref_contacts_at(r, k);
    o << num(f.t) << ',' << num(f.mpjpe_mm) << ',' << num(f.world_mpjpe_mm) << ',' << num(f.root_height_m) << ','
      << num(f.ref_root_height_m) << ',' << num(f.height_dev_m) << ',' << num(f.orient_dev_rad) << ','
      << num(f.horiz_dev_m) << ',' << int(rc[0]) << ',' << int(rc[1]) << ',' << int(rc[2]) << ',' << int(rc[3])
      << ',' << int(f.sim_contact[0]) << ',' << int(f.sim_contact[1]) << ',' << num(residual_at(r, k)) << ','
      << num(f.assist_force_g) << ',' << num(f.assist_torque_g) << ',' << num(f.max_torque_ratio);
    for (double tau : r.stage2.frame_torques[k]) o << ',' << num(tau);
    o << '\n';
  }
  return o.str();
}

std::string series_svg(const GateResult& r) {
  const auto& fr = r.stage2.frames;
  const std::vector<Panel> panels = panels_of(r);
  const double w = 800, h = 70, gap = 30, left = 10;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w + 80 << "\" height=\""
    << 40 + static_cast<double>(panels.size()) * (h + gap) << "\" font-family=\"sans-serif\">\n"
    << "<text x=\"10\" y=\"20\" font-size=\"13\">band " << r.band << " (" << r.band_name << "), survived "
    << (r.survived ? "yes" : "no") << ", tracked " << num(r.tracked_s) << " s of " << num(r.duration_s)
    << " s</text>\n";
  if (fr.empty()) return o.str() + "</svg>\n";
  std::vector<double> t(fr.size());
  for (std::size_t k = 0; k < fr.size(); ++k) t[k] = fr[k].t;
  const double tmax = std::max(r.duration_s, 1e-9);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const double y0 = 40 + static_cast<double>(p) * (h + gap);
    std::vector<double> y(fr.size());
    for (std::size_t k = 0; k < fr.size(); ++k) y[k] = panels[p].value(k);
    o << "<text x=\"" << left << "\" y=\"" << y0 - 4 << "\" font-size=\"11\">" << panels[p].title << "</text>\n"
      << "<rect x=\"" << left << "\" y=\"" << y0 << "\" width=\"" << w << "\" height=\"" << h
      << "\" fill=\"none\" stroke=\"#ccc\"/>\n";
    polyline(o, t, y, left, y0, w, h, tmax);
  }
  return o.str() + "</svg>\n";
}

Status write_report(const GateResult& r, const std::vector<std::string>& joint_names, const std::string& out_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) return make_error("report_write_failed", ec.message(), out_dir);
  const std::pair<std::string, std::string> files[] = {{"series.csv", series_csv(r, joint_names)},
                                                       {"series.svg", series_svg(r)}};
  for (const auto& [name, text] : files) {
    const std::string path = out_dir + "/" + name;
    std::ofstream f(path, std::ios::binary);
    f << text;
    if (!f) return make_error("report_write_failed", "cannot write " + path, path);
  }
  return ok_status();
}

}  // namespace han::validator
