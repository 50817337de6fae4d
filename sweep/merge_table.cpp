#include "sweep/merge_table.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sweep/text.h"

namespace has::sweep {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// Why a job has no result: the error line of its log (hybrid-studio prints one line
// starting with "hybrid-studio: error:"), with the exit status the runner appended.
std::string reason_from_log(const fs::path& log) {
  if (!fs::exists(log)) return "not run (no log)";
  std::istringstream in(read_whole_file(log));
  std::string line, error, status, last;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line.rfind("hybrid-studio: error:", 0) == 0 || line.rfind("hybrid-studio sweep:", 0) == 0) error = line;
    else if (line.rfind("sweep: the job", 0) == 0) status = line.substr(7);
    else last = line;
  }
  std::string reason = !error.empty() ? error : !last.empty() ? last : "no result and an empty log";
  if (!status.empty()) reason += " (" + status + ")";
  return reason;
}

double number(const Json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : kNoValue;
}

void read_plan_result(const fs::path& summary_path, CaseResult* c) {
  const Json s = Json::parse(read_whole_file(summary_path), nullptr, false);
  if (s.is_discarded() || !s.is_object())
    throw ManifestError(summary_path.string() + ": not a plan summary (unreadable JSON)");
  c->cost = number(s, "cost");
  c->Um = number(s, "Um");
  c->Ua = number(s, "Ua");
  c->iterations = number(s, "iterations");
  c->time_ms = number(s, "solve_ms");
  const double theta_des = s["settings"]["x_des"][0].get<double>();
  c->terminal_error = std::abs(s["final_state"][0].get<double>() - theta_des);
}

// An executed run (record's CSV: t, theta, omega, P1, P2, i, vv1, vv2, vm, ...):
// terminal and RMS error of theta against the target angle, the summed squared
// commands (Um, Ua as plan reports them) and the run's cost under the scenario's
// weights: sum of dt u'Wu u over the control rows plus the terminal term at its end.
void read_run_result(const fs::path& csv_path, const Json& scenario, CaseResult* c) {
  std::istringstream in(read_whole_file(csv_path));
  std::string line;
  std::getline(in, line);
  const double dt = scenario["dt"].get<double>();
  const double theta_des = scenario["x_des"][0].get<double>();
  double squared = 0.0, running = 0.0, um = 0.0, ua = 0.0;
  std::vector<double> last;
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::vector<bool> present;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) {
      present.push_back(!f.empty());
      v.push_back(f.empty() ? 0.0 : std::strtod(f.c_str(), nullptr));
    }
    if (v.size() < 9) throw ManifestError(csv_path.string() + ": a row with fewer than 9 columns");
    squared += (v[1] - theta_des) * (v[1] - theta_des);
    if (present[6] && present[7] && present[8]) {
      for (int k = 0; k < 3; ++k) running += dt * scenario["Wu"][k].get<double>() * v[6 + k] * v[6 + k];
      ua += v[6] * v[6] + v[7] * v[7];
      um += v[8] * v[8];
    }
    last = v;
    ++rows;
  }
  if (rows == 0) throw ManifestError(csv_path.string() + ": an executed run without rows");
  double terminal = 0.0;
  for (int k = 0; k < 5; ++k) {
    const double e = scenario["x_des"][k].get<double>() - last[1 + k];
    terminal += scenario["Wx"][k].get<double>() * e * e;
  }
  c->cost = running + terminal;
  c->Um = um;
  c->Ua = ua;
  c->terminal_error = std::abs(last[1] - theta_des);
  c->rms_tracking_error = std::sqrt(squared / rows);
}

// Empty for no value; else the shortest text that reads back as the same double.
std::string field(double v) { return std::isnan(v) ? std::string() : to_string(AxisValue{false, v, {}}); }

}  // namespace

const char* to_string(CaseStatus status) {
  switch (status) {
    case CaseStatus::kOk: return "ok";
    case CaseStatus::kFailed: return "failed";
    case CaseStatus::kNotRun: return "not_run";
  }
  return "?";
}

MergedSweep collect_results(const std::string& dir) {
  const CaseTable table = read_case_table(dir);
  MergedSweep out;
  out.axis_names = table.axis_names;
  const fs::path root(dir);
  for (const auto& row : table.rows) {
    CaseResult c;
    c.name = row[0];
    c.axis_values.assign(row.begin() + 1, row.end());
    const fs::path result = root / "results" / c.name;
    const fs::path done = table.run_jobs ? result / "run.csv" : result / "summary.json";
    if (fs::exists(done)) {
      c.status = CaseStatus::kOk;
      if (table.run_jobs) {
        read_run_result(done, Json::parse(read_whole_file(root / "cases" / (c.name + ".json"))), &c);
      } else {
        read_plan_result(done, &c);
      }
    } else {
      const fs::path log = root / "logs" / (c.name + ".log");
      c.status = fs::exists(log) ? CaseStatus::kFailed : CaseStatus::kNotRun;
      c.reason = reason_from_log(log);
    }
    out.cases.push_back(std::move(c));
  }
  return out;
}

std::string merged_csv(const MergedSweep& sweep) {
  std::string csv = "case";
  for (const std::string& a : sweep.axis_names) csv.append(",").append(csv_field(a));
  csv += ",status,cost,Um,Ua,terminal_error,rms_tracking_error,iterations,time_ms,reason\n";
  for (const CaseResult& c : sweep.cases) {
    csv += c.name;
    for (const std::string& v : c.axis_values) csv.append(",").append(csv_field(v));
    csv.append(",").append(to_string(c.status));
    for (double v : {c.cost, c.Um, c.Ua, c.terminal_error, c.rms_tracking_error, c.iterations, c.time_ms})
      csv.append(",").append(field(v));
    csv.append(",").append(csv_field(c.reason)).append("\n");
  }
  return csv;
}

std::string merge_summary(const MergedSweep& sweep) {
  std::size_t ok = 0, failed = 0, not_run = 0;
  const CaseResult* cheapest = nullptr;
  double worst = -1.0;
  for (const CaseResult& c : sweep.cases) {
    if (c.status == CaseStatus::kOk) {
      ++ok;
      if (!cheapest || c.cost < cheapest->cost) cheapest = &c;
      worst = std::max(worst, c.cost);
    }
    failed += c.status == CaseStatus::kFailed;
    not_run += c.status == CaseStatus::kNotRun;
  }
  std::ostringstream s;
  s << sweep.cases.size() << " cases: " << ok << " ok, " << failed << " failed, " << not_run << " not run\n";
  if (cheapest && !std::isnan(cheapest->cost)) {
    s << "cost from " << field(cheapest->cost) << " (" << cheapest->name;
    for (std::size_t a = 0; a < sweep.axis_names.size(); ++a)
      s << (a ? ", " : ": ") << sweep.axis_names[a] << " = " << cheapest->axis_values[a];
    s << ") to " << field(worst) << "\n";
  }
  int shown = 0;
  for (const CaseResult& c : sweep.cases)
    if (c.status != CaseStatus::kOk && shown++ < 5) s << "  " << c.name << " " << to_string(c.status) << ": " << c.reason << "\n";
  return s.str();
}

double axis_number(const MergedSweep& sweep, const CaseResult& c, const std::string& name) {
  const auto it = std::find(sweep.axis_names.begin(), sweep.axis_names.end(), name);
  if (it == sweep.axis_names.end()) return kNoValue;
  const std::string& text = c.axis_values[it - sweep.axis_names.begin()];
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return end && *end == '\0' && !text.empty() ? v : kNoValue;
}

}  // namespace has::sweep
