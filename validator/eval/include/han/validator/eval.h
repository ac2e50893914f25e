// Evaluating the gate on a folder of labelled motions (`hanctl eval`, the tables in docs/validator.md):
// every motion file, optionally cut into consecutive windows, optionally with the zoo's fakes made from
// each, run on a pool of threads (one mjData per run, the gate's model shared read-only), then the
// per-case rows, the per-clip table, the confusion matrix and the reason counts.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "han/eip712/result.h"
#include "han/validator/gate.h"
#include "han/validator/motion.h"

namespace han::validator {

/// One motion to evaluate, with its label.
struct EvalCase {
  std::string name;        ///< file stem, then "@<start>s" for a window, then ":<fake kind>" for a fake
  std::string clip;        ///< the file stem it came from
  std::string kind;        ///< "real" for the motion as given, else the fake kind
  bool feasible = true;    ///< the label (fakes: always false)
  double start_s = 0;      ///< where the window starts in the clip
  Motion motion;
  /// Set when the case cannot reach the gate: the file could not be read, or (the NaN fake) its encoding
  /// is refused by the reader. The gate never runs on it.
  std::optional<Error> input_error;
};

struct EvalLoadOptions {
  double csv_fps = 30.0;     ///< frame rate of CSV files (JSON files carry their own)
  double window_s = 0;       ///< > 0: cut each clip into consecutive windows of this length
  int max_windows = 0;       ///< > 0: at most this many windows per clip, spread evenly over it
  bool fakes = false;        ///< also make every fake (fake_kind_names()) from each case
  /// Label overrides by file stem (true = feasible); files not named are feasible.
  std::map<std::string, bool> labels;
};

/// Reads every .csv and .json file of `dir` (sorted by name; other files are ignored) and builds the cases.
/// Fails with `eval_no_motions` when the folder has none, `eval_io_error` when it cannot be listed.
Result<std::vector<EvalCase>> load_eval_cases(const std::string& dir, const Robot& robot,
                                              const EvalLoadOptions& options);

/// The cases of one motion file (a file that cannot be read is one case with its input_error).
std::vector<EvalCase> load_eval_file(const std::string& path, const Robot& robot, const EvalLoadOptions& options);

/// What cut_windows does with a remainder shorter than half a window: drop it (evaluation, where every
/// window should be about one length) or join it to the last window (cutting an episode into segments to
/// submit, where no frame may be lost; the last segment is then up to 1.5 windows long).
enum class ShortRemainder { drop, join };

/// Consecutive windows of `window_s` with their start times; neighbours share their boundary frame; a
/// shorter remainder is kept when it is at least half a window (else dropped or joined, `remainder`); a
/// motion no longer than one window is returned whole.
std::vector<std::pair<double, Motion>> cut_windows(const Motion& m, double window_s,
                                                   ShortRemainder remainder = ShortRemainder::drop);

/// Reads `name,feasible|infeasible` lines (a header line `name,label` is allowed). Fails with
/// `eval_labels_invalid` naming the line.
Result<std::map<std::string, bool>> parse_eval_labels(const std::string& text);

/// What the gate said about one case.
struct EvalRow {
  std::string name, clip, kind;
  bool feasible = true;
  double start_s = 0;
  bool ran = false;              ///< false: input_error (refused as input) or the gate returned an error
  std::string error_code;        ///< when !ran
  bool survived = false;
  Band band = Band::reject;
  std::string band_name;
  double tracked_s = 0, duration_s = 0;
  double mpjpe_mm = 0, foot_skate_cm_s = 0;
  double residual_g_mean = 0, residual_g_peak = 0, residual_g_window_peak = 0;
  double assist_g_mean = 0, assist_g_peak = 0;
  std::vector<Reason> reasons;
  std::vector<Reason> checks;    ///< stage 1's worst value per kinematic check (GateResult::stage1.checks)
  double wall_s = 0;
  /// Accepted: survived at band ≥ 3 (C). A fake is caught when it is not accepted.
  bool accepted() const { return ran && survived && is_accepted(band); }
};

struct EvalRunOptions {
  std::optional<double> assist_budget;  ///< overrides the config's budget (0 = pure physics)
  int jobs = 0;                         ///< worker threads; ≤ 0: std::thread::hardware_concurrency()
  /// Called after each case (from a worker thread, serialised): cases done, total.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

/// Runs every case through `gate`. Rows come back in the cases' order, whatever `jobs` is.
std::vector<EvalRow> run_eval(const Gate& gate, const std::vector<EvalCase>& cases, const EvalRunOptions& options);

/// Stage 1 alone on every case, no simulation (`hanctl eval --stage1-only`: calibrating the thresholds on
/// large sets quickly): rows with `ran`, `checks`, residual_g_mean, residual_g_window_peak,
/// foot_skate_cm_s and duration_s set, and `reasons` the bands' reject reasons that stage 1 alone gives
/// (stage 2 taken as tracked to the end).
/// `progress` as in run_eval (called from this thread).
std::vector<EvalRow> run_eval_stage1(const Gate& gate, const std::vector<EvalCase>& cases,
                                     const std::function<void(std::size_t done, std::size_t total)>& progress = {});

/// Counts over a set of rows (all real ones, all fakes, one fake kind, one clip).
struct EvalTally {
  int cases = 0;
  int ran = 0;
  int survived = 0;
  int accepted = 0;             ///< survived with band ≥ 3 (C)
  double mpjpe_mm_survivors = 0;  ///< mean over survivors
  double assist_g_mean = 0;     ///< mean over cases that ran
  double wall_s = 0;            ///< sum
  std::map<std::string, int> reasons;  ///< cases with each reason code (a code counts once per case)
  void add(const EvalRow& r);
  void finish();                ///< turns the sums into means
};

struct EvalSummary {
  EvalTally real;     ///< label feasible
  EvalTally fakes;    ///< label infeasible
  std::map<std::string, EvalTally> by_kind;   ///< "real" and each fake kind
  std::map<std::string, EvalTally> by_clip;   ///< feasible rows of each clip
  // The confusion matrix: rows the label, columns the verdict.
  int feasible_accepted = 0, feasible_rejected = 0, infeasible_accepted = 0, infeasible_rejected = 0;
};

EvalSummary summarize_eval(const std::vector<EvalRow>& rows);

/// The human tables: per clip (feasible rows grouped), per kind, the confusion matrix, reasons by code.
std::string format_eval_tables(const EvalSummary& s);
/// One line per case.
std::string format_eval_rows(const std::vector<EvalRow>& rows);
/// Per stage-1 check (and the residual's mean and windowed peak, φ, with the limits of `bands`): its
/// limit, the feasible cases' percentiles (50, 95, 99, max) and each fake kind's median — what the
/// thresholds are set from.
std::string format_check_distributions(const std::vector<EvalRow>& rows, const BandConfig& bands);
/// CSV, one row per case, with a header; the stage-1 check values come last, one column per code.
std::string eval_rows_csv(const std::vector<EvalRow>& rows);
/// {"rows": [...], "summary": {...}}.
nlohmann::json eval_json(const std::vector<EvalRow>& rows, const EvalSummary& s);

}  // namespace han::validator
