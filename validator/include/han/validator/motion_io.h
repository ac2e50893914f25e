// Motion encodings (SPEC §4.1): JSON and the LAFAN1→G1 CSV convention, their writers, the canonical bytes
// and episodeHash. Every reader validates (SPEC §2 step 1) and names the offending frame and column.
//
// JSON schema (UTF-8, one object):
//   {
//     "fps": 30,                                  // number, required, in [min_fps, max_fps]
//     "joint_names": ["left_hip_pitch_joint", …], // optional; when present, count = joint count, and when
//                                                  // MotionLimits::joint_names is set, equal to it
//     "frames": [                                  // required, ≥ min_frames entries
//       {"root_pos": [x, y, z],                    // m, world, z up
//        "root_quat_wxyz": [w, x, y, z],           // unit within quat_tolerance; renormalised
//        "joints": [q0, …, q28],                   // rad, robot profile order
//        "contacts": [lh, lt, rh, rt]}             // optional 0/1 (or true/false); all frames or none
//     ]
//   }
// Unknown keys are ignored (their values may be any JSON, nested at most 64 deep); a key repeated in one
// object is an error. The reader is streaming (SAX): memory is the motion itself, not a document tree, and
// it stops at max_duration_s·max_fps + 1 frames or, with expected_joints set, at the first longer frame.
//
// CSV (LAFAN1→G1 convention): no header, one frame per line, comma-separated, `x,y,z,qx,qy,qz,qw` (note
// xyzw) then the joints; fps is not in the file (30 unless told). Extension: 4 trailing 0/1 columns are
// the contact flags [lh, lt, rh, rt] (so a row has 7+J or 7+J+4 columns, the same in every row; with
// MotionLimits::expected_joints = 0 there is no telling, and every column after the 7th is a joint).
// Blank lines and a trailing newline are ignored; `\r\n` is accepted. A number below a double's range
// (1e-400) reads as the nearest double (0 or a subnormal), as in JSON; one above it (1e999) is non-finite.
//
// Error codes (Error::code; Error::field names the place):
//   motion_parse_error      malformed JSON / number, wrong JSON type       field: JSON path or "row R, column C"
//   motion_column_count     CSV row or JSON array of the wrong length       field: "row R" / "frames[i].joints"
//   motion_non_finite       NaN or ±inf                                     field: "frames[i].joints[j]" / "row R, column C"
//   motion_bad_quaternion   zero or ‖q‖ not within quat_tolerance of 1      field: "frames[i].root_quat_wxyz" / "row R"
//   motion_bad_contact_flag a flag that is not 0/1, or flags in only some frames
//   motion_too_few_frames   fewer than min_frames                           field: "frames"
//   motion_bad_fps          fps outside [min_fps, max_fps] or not finite    field: "fps"
//   motion_joint_count      joint count ≠ expected_joints                   field: "frames[i].joints" / "row R"
//   motion_joint_names      joint_names differ from the robot's             field: "joint_names[j]"
//   motion_too_long         duration (frames−1)/fps above max_duration_s    field: "frames"
//   motion_too_large        input above max_bytes                           field: ""
//   motion_io_error         the file cannot be read, or is not a regular file (a directory, FIFO)  field: the path
//   motion_duplicate_key    a JSON object names the same key twice          field: "fps" / "frames[i].joints"
// Rows, columns and frame indices in messages: CSV rows and columns 1-based, JSON indices 0-based.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "han/eip712/bytes.h"
#include "han/eip712/result.h"
#include "han/validator/motion.h"

namespace han::validator {

/// Bounds a motion must satisfy (SPEC §2 step 1). The gateway fills them from config and the robot.
struct MotionLimits {
  int expected_joints = 29;            ///< the robot's joint count; 0 accepts any (uniform) count
  std::vector<std::string> joint_names;  ///< when non-empty, a JSON "joint_names" must equal it
  int min_frames = 2;
  double min_fps = 10.0;
  double max_fps = 240.0;
  double max_duration_s = 600.0;
  double quat_tolerance = 1e-3;        ///< | ‖q‖ − 1 | allowed before renormalising
  std::size_t max_bytes = 64u << 20;   ///< input size bound
};

enum class MotionFormat { json, csv };

/// The CSV convention's frame rate when none is given.
inline constexpr double kCsvDefaultFps = 30.0;

/// Checks a programmatically built motion against `limits` and the Motion invariants; renormalises each
/// quaternion whose norm is within tolerance (idempotent: an already normalised one is left bit-exact).
/// Fields are named as in the JSON schema. Generators (the zoo) must pass their output through this.
Result<Motion> validate_motion(Motion motion, const MotionLimits& limits);

Result<Motion> parse_motion_json(std::string_view text, const MotionLimits& limits);
/// `fps` is the frame rate the caller was told (kCsvDefaultFps by convention).
Result<Motion> parse_motion_csv(std::string_view text, double fps, const MotionLimits& limits);
/// Dispatches on `format`.
Result<Motion> parse_motion(std::string_view text, MotionFormat format, double csv_fps,
                            const MotionLimits& limits);

/// Reads a regular file (opened without blocking, so a FIFO is refused, not waited on). `format` empty: by
/// extension (.csv → csv, anything else json). `fps`, when given, must be finite and positive; it is used
/// for CSV (kCsvDefaultFps when empty); for JSON it must equal the file's fps (motion_bad_fps).
Result<Motion> read_motion_file(const std::string& path, std::optional<MotionFormat> format,
                                std::optional<double> fps, const MotionLimits& limits);
/// "json" / "csv" → MotionFormat; anything else `motion_bad_format`.
Result<MotionFormat> parse_motion_format(std::string_view name);

/// Writers. Numbers are written in shortest round-trip form, so reading back gives bit-identical values
/// (and the same episodeHash). The CSV writer writes the contact columns when the motion has flags.
std::string write_motion_json(const Motion& m, const std::vector<std::string>& joint_names = {});
std::string write_motion_csv(const Motion& m);
Status write_motion_file(const std::string& path, const Motion& m, MotionFormat format);

/// SPEC §4.1 canonical bytes: "HNMOTION1", BE u32 frameCount, u32 round(fps·1000), u32 jointCount,
/// u32 contactFlagCount (0|4), then per frame root pos (3), quat wxyz (4), joints as big-endian IEEE-754
/// float64, then the contact flags as u8 0/1.
Bytes canonical_motion_bytes(const Motion& m);

/// keccak256(canonical_motion_bytes(m)).
Bytes32 episode_hash(const Motion& m);

}  // namespace han::validator
