// The LAFAN1→G1 CSV convention: no header, `x,y,z,qx,qy,qz,qw` then the joints (xyzw!), optionally the
// four contact flags as trailing columns (this project's extension).
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

#include "han/validator/motion_io.h"

namespace han::validator {
namespace {

std::string cell(std::size_t row, std::size_t col) {
  return "row " + std::to_string(row + 1) + ", column " + std::to_string(col + 1);
}

// from_chars refuses a number beyond a double's range. Overflow (1e999) becomes ±inf (non-finite, refused
// below); underflow (1e-400) becomes 0 or a subnormal, the value strtod gives, as the JSON reader does.
double nearest_double(std::string_view tok) {
  const std::string text(tok);
  return std::strtod(text.c_str(), nullptr);
}

// Splits one line into cells (no quoting in this convention) and parses each as a double.
Status parse_row(std::string_view line, std::size_t row, std::vector<double>& cells) {
  cells.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string_view tok = line.substr(start, comma == std::string_view::npos ? line.npos : comma - start);
    while (!tok.empty() && (tok.front() == ' ' || tok.front() == '\t')) tok.remove_prefix(1);
    while (!tok.empty() && (tok.back() == ' ' || tok.back() == '\t')) tok.remove_suffix(1);
    if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
    double v = 0;
    const auto res = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    const bool whole = !tok.empty() && res.ptr == tok.data() + tok.size();
    if (whole && res.ec == std::errc::result_out_of_range) v = nearest_double(tok);
    if (!whole || (res.ec != std::errc{} && res.ec != std::errc::result_out_of_range))
      return make_error("motion_parse_error", "not a number", cell(row, cells.size()));
    if (!std::isfinite(v)) return make_error("motion_non_finite", "number is not finite", cell(row, cells.size()));
    cells.push_back(v);
    if (comma == std::string_view::npos) return ok_status();
    start = comma + 1;
  }
}

// Maps a check on the built motion ("frames[i]…") to the CSV place ("row i+1…").
Error to_csv_field(Error e, std::size_t joints, const std::vector<std::size_t>& frame_rows) {
  const auto lb = e.field.find('[');
  if (e.field.rfind("frames[", 0) != 0 || lb == std::string::npos) return e;
  const std::size_t index = std::stoul(e.field.substr(lb + 1));
  const std::size_t frame = index < frame_rows.size() ? frame_rows[index] : index;
  std::size_t col = 0;
  bool has_col = true;
  if (e.field.find("root_quat_wxyz") != std::string::npos) {
    has_col = false;
  } else if (const auto p = e.field.find("contacts["); p != std::string::npos) {
    col = 7 + joints + std::stoul(e.field.substr(p + 9));
  } else if (const auto q = e.field.find("joints["); q != std::string::npos) {
    col = 7 + std::stoul(e.field.substr(q + 7));
  } else {
    has_col = false;
  }
  e.field = has_col ? cell(frame, col) : "row " + std::to_string(frame + 1);
  return e;
}

Status row_to_frame(const std::vector<double>& c, std::size_t row, std::size_t joints, bool contacts,
                    MotionFrame& f) {
  f.root_pos = {c[0], c[1], c[2]};
  f.root_quat_wxyz = {c[6], c[3], c[4], c[5]};
  f.joints.assign(c.begin() + 7, c.begin() + 7 + static_cast<std::ptrdiff_t>(joints));
  if (!contacts) return ok_status();
  std::array<std::uint8_t, 4> flags{};
  for (std::size_t k = 0; k < 4; ++k) {
    const double v = c[7 + joints + k];
    if (v != 0.0 && v != 1.0)
      return make_error("motion_bad_contact_flag", "a contact flag must be 0 or 1", cell(row, 7 + joints + k));
    flags[k] = v == 1.0 ? 1 : 0;
  }
  f.contacts = flags;
  return ok_status();
}

}  // namespace

Result<Motion> parse_motion_csv(std::string_view text, double fps, const MotionLimits& limits) {
  if (text.size() > limits.max_bytes) return make_error("motion_too_large", "motion above the size limit");
  if (!std::isfinite(fps) || fps < limits.min_fps || fps > limits.max_fps)  // before reading any frame
    return make_error("motion_bad_fps", "fps must be a number in [" + std::to_string(limits.min_fps) + ", " +
                                            std::to_string(limits.max_fps) + "]", "fps");
  Motion m;
  m.fps = fps;
  std::vector<double> cells;
  std::vector<std::size_t> frame_rows;
  std::size_t columns = 0, joints = 0, row = 0, pos = 0;
  bool contacts = false;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view line = text.substr(pos, nl - pos);
    pos = nl + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos) { ++row; continue; }
    if (auto s = parse_row(line, row, cells); !s) return s.error();
    if (columns == 0) {
      columns = cells.size();
      const std::size_t expected = static_cast<std::size_t>(limits.expected_joints);
      contacts = limits.expected_joints > 0 ? columns == 7 + expected + 4 : false;
      joints = columns >= 7 + (contacts ? 4 : 0) ? columns - 7 - (contacts ? 4 : 0) : 0;
      if (columns < 7 || (limits.expected_joints > 0 && joints != expected))
        return make_error("motion_column_count",
                          std::to_string(columns) + " columns, expected " + std::to_string(7 + expected) +
                              " (or " + std::to_string(11 + expected) + " with contact flags)",
                          "row " + std::to_string(row + 1));
    } else if (cells.size() != columns) {
      return make_error("motion_column_count",
                        std::to_string(cells.size()) + " columns, the first row has " + std::to_string(columns),
                        "row " + std::to_string(row + 1));
    }
    if (static_cast<double>(m.frames.size()) > limits.max_duration_s * fps)  // stop reading what cannot pass
      return make_error("motion_too_long", "more frames than max_duration_s allows at this fps", "frames");
    MotionFrame f;
    if (auto s = row_to_frame(cells, row, joints, contacts, f); !s) return s.error();
    m.frames.push_back(std::move(f));
    frame_rows.push_back(row);
    ++row;
  }
  auto v = validate_motion(std::move(m), limits);
  if (!v) return to_csv_field(v.error(), joints, frame_rows);
  return v;
}

std::string write_motion_csv(const Motion& m) {
  std::string out;
  char buf[40];
  auto put = [&](double x, bool comma) {
    if (comma) out.push_back(',');
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    out.append(buf, r.ptr);
  };
  for (const MotionFrame& f : m.frames) {
    put(f.root_pos[0], false);
    put(f.root_pos[1], true);
    put(f.root_pos[2], true);
    put(f.root_quat_wxyz[1], true);
    put(f.root_quat_wxyz[2], true);
    put(f.root_quat_wxyz[3], true);
    put(f.root_quat_wxyz[0], true);
    for (double q : f.joints) put(q, true);
    if (f.contacts)
      for (std::uint8_t c : *f.contacts) out.append(c ? ",1" : ",0");
    out.push_back('\n');
  }
  return out;
}

}  // namespace han::validator
