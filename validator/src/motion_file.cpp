// Motion files: format dispatch, reading and writing.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <fstream>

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

namespace {

// Opens without blocking (a FIFO would wait for a writer) and checks the descriptor itself, so that a
// directory, FIFO or device is named as such and never read.
Result<std::string> read_regular_file(const std::string& path, std::size_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return make_error("motion_io_error", "cannot open the motion file", path);
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return make_error("motion_io_error", "not a regular file", path);
  }
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    ::close(fd);
    return make_error("motion_too_large", "motion file above the size limit", path);
  }
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::read(fd, text.data() + done, text.size() - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (done != text.size()) return make_error("motion_io_error", "cannot read the motion file", path);
  return text;
}

}  // namespace

Result<Motion> read_motion_file(const std::string& path, std::optional<MotionFormat> format,
                                std::optional<double> fps, const MotionLimits& limits) {
  if (fps && !(std::isfinite(*fps) && *fps > 0))
    return make_error("motion_bad_fps", "fps must be a positive number", "fps");
  auto text = read_regular_file(path, limits.max_bytes);
  if (!text) return text.error();
  const bool csv_ext = path.size() >= 4 && path.compare(path.size() - 4, 4, ".csv") == 0;
  const MotionFormat f = format.value_or(csv_ext ? MotionFormat::csv : MotionFormat::json);
  auto m = parse_motion(*text, f, fps.value_or(kCsvDefaultFps), limits);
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
