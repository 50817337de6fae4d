// Reading a sweep's results back: one row per case with its axis values and what its
// job produced, or why it did not (the reason from its log). No plotting here: merge's
// figures are drawn by app/sweep_figures.h in hybrid-studio-gui.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "sweep/sweep_folder.h"

namespace has::sweep {

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

enum class CaseStatus { kOk, kFailed, kNotRun };
const char* to_string(CaseStatus status);  // "ok", "failed", "not_run"

struct CaseResult {
  std::string name;
  std::vector<std::string> axis_values;  // as in cases.csv
  CaseStatus status = CaseStatus::kNotRun;
  std::string reason;             // failed or not run: why, from the job's log
  double cost = kNoValue;               // the plan's, or the executed run's under the same weights
  double Um = kNoValue, Ua = kNoValue;  // summed squared motor and valve commands (engine/trajectory.h)
  double terminal_error = kNoValue;     // |theta_N - theta_des| [rad]
  double rms_tracking_error = kNoValue; // executed runs: RMS of theta - theta_des over the run [rad]
  double iterations = kNoValue;
  double time_ms = kNoValue;            // the job's solve time
};

struct MergedSweep {
  std::vector<std::string> axis_names;
  std::vector<CaseResult> cases;
};

// Reads DIR/sweep.json, DIR/cases.csv and every case's result or log. Throws
// ManifestError for a folder that holds no sweep or an unreadable result.
MergedSweep collect_results(const std::string& dir);

// The table: case, the axes, status, cost, Um, Ua, terminal_error,
// rms_tracking_error, iterations, time_ms, reason (empty fields where there is none).
std::string merged_csv(const MergedSweep& sweep);

// A few lines: counts by status, the cost range, the cheapest case, and the first
// failures with their reasons.
std::string merge_summary(const MergedSweep& sweep);

// The value of axis `name` of a case as a number (NaN for text or an unknown axis).
double axis_number(const MergedSweep& sweep, const CaseResult& c, const std::string& name);

}  // namespace has::sweep
