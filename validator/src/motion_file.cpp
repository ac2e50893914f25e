// Motion files: format dispatch, reading and writing.
#include <cmath>
#include <fstream>
#include <sstream>

#include "han/validator/motion_io.h"

namespace han::validator {

Result<MotionFormat> parse_motion_format(std::string_view name) {
  if (name == "json") return MotionFormat::json;
  if (name == "csv") return MotionFormat::csv;
  return make_error("motion_bad_format", "format must be json or csv", "format");
}

Result<Motion> parse_motion(std::string_view text, MotionFormat format, double csv_fps,
                            const MotionLimits& limits) {
  return format == MotionFormat::csv ? parse_motion_csv(text, csv_fps, limits)
                                     : parse_motion_json(text, limits);
}

Result<Motion> read_motion_file(const std::string& path, std::optional<MotionFormat> format,
                                std::optional<double> fps, const MotionLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error("motion_io_error", "cannot open the motion file", path);
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::size_t>(in.tellg());
  if (size > limits.max_bytes) return make_error("motion_too_large", "motion file above the size limit", path);
  in.seekg(0);
  std::string text(size, '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(size)))
    return make_error("motion_io_error", "cannot read the motion file", path);
  const bool csv_ext = path.size() >= 4 && path.compare(path.size() - 4, 4, ".csv") == 0;
  const MotionFormat f = format.value_or(csv_ext ? MotionFormat::csv : MotionFormat::json);
  auto m = parse_motion(text, f, fps.value_or(kCsvDefaultFps), limits);
  if (m && f == MotionFormat::json && fps && std::abs(*fps - m->fps) > 1e-9)
    return make_error("motion_bad_fps", "--fps differs from the file's fps", "fps");
  return m;
}

Status write_motion_file(const std::string& path, const Motion& m, MotionFormat format) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return make_error("motion_io_error", "cannot create the motion file", path);
  out << (format == MotionFormat::csv ? write_motion_csv(m) : write_motion_json(m));
  if (!out) return make_error("motion_io_error", "cannot write the motion file", path);
  return ok_status();
}

}  // namespace han::validator
