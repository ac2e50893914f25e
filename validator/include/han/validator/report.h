// `hanctl validate --report OUT`: the per-frame series of a gate run as OUT/series.csv and a plot of
// them as OUT/series.svg (OUT is a folder, created if missing).
#pragma once

#include <string>

#include "han/eip712/result.h"
#include "han/validator/gate.h"

namespace han::validator {

/// CSV header + one row per evaluated frame: t, mpjpe_mm, world_mpjpe_mm, root_height_m,
/// ref_root_height_m, height_dev_m, orient_dev_rad, horiz_dev_m, ref contacts (4), sim contacts (2),
/// residual_g, assist_force_g, assist_torque_g, max_torque_ratio, then tau_<joint> per joint.
std::string series_csv(const GateResult& r, const std::vector<std::string>& joint_names);
/// Stacked SVG line plots of the main series (hand-written polylines).
std::string series_svg(const GateResult& r);
/// Writes both files. Fails with `report_write_failed` naming the path.
Status write_report(const GateResult& r, const std::vector<std::string>& joint_names, const std::string& out_dir);

}  // namespace han::validator
