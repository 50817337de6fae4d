#include "app/studies.h"

#include <algorithm>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "app/gui_handoff.h"
#include "app/output_files.h"
#include "app/sweep_figures.h"
#include "sweep/expand.h"
#include "sweep/local_runner.h"
#include "sweep/manifest.h"
#include "sweep/merge_table.h"
#include "sweep/sweep_folder.h"

namespace has {
namespace {

namespace fs = std::filesystem;

// What a successful run is (the criterion): the angle within 0.01 rad of the
// target when the simulation ends.
constexpr double kSuccessRad = 0.01;

std::string planning_executable() {
  const std::string lean = sibling_executable("hybrid-studio");
  if (!fs::exists(lean)) throw std::runtime_error("the studies need " + lean + " (the planning executable) beside this one");
  return lean;
}

// Runs one manifest into folder/name and merges it; returns the merged table.
sweep::MergedSweep run_study(const std::string& manifest_name, const std::string& folder, const std::string& exe,
                             std::ostream& log) {
  const std::string manifest_path = std::string(HAS_ASSET_DIR) + "/sweeps/" + manifest_name + ".json";
  const sweep::Manifest manifest = sweep::load_manifest(manifest_path);
  const sweep::Expansion expansion = sweep::expand_manifest(manifest);
  const std::vector<sweep::Job> jobs = sweep::make_jobs(expansion, manifest.plan);
  const std::string dir = (fs::path(folder) / manifest_name).string();
  sweep::write_sweep_folder(dir, manifest, expansion, jobs, exe);
  log << manifest_name << ": " << jobs.size() << " cases\n";
  const int workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const sweep::RunReport r = sweep::run_jobs_locally(jobs, dir, exe, workers, log);
  log << manifest_name << ": " << r.succeeded << " ok, " << r.failed << " failed, " << r.skipped
      << " already complete, " << r.seconds << " s\n";
  sweep::MergedSweep merged = sweep::collect_results(dir);
  write_file_atomically(dir + "/merged.csv", sweep::merged_csv(merged));
  write_pareto_png(merged, merged.axis_names.front(), dir + "/pareto.png");
  if (std::string why = write_heat_map_png(merged, merged.axis_names[0], merged.axis_names[1], dir + "/heatmap.png");
      !why.empty())
    log << manifest_name << ": no heat map: " << why << "\n";
  return merged;
}

// The motor's share of the joint torque over a plan: sum |tau_m| / (sum |tau_m| +
// sum |tau_a|) over its control rows (trajectory.csv columns 9 and 10).
double motor_share(const fs::path& trajectory) {
  std::ifstream in(trajectory);
  std::string line;
  std::getline(in, line);
  double motor = 0.0, muscles = 0.0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
    if (f.size() < 11 || f[6].empty()) continue;  // the final state has no control
    muscles += std::abs(std::stod(f[9]));
    motor += std::abs(std::stod(f[10]));
  }
  return motor + muscles > 0.0 ? motor / (motor + muscles) : sweep::kNoValue;
}

std::string number(double v, const char* format = "%.3g") {
  if (std::isnan(v)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

void design_table(const sweep::MergedSweep& m, const std::string& dir, const std::string& title, std::ostream& md) {
  std::set<double> kis, alphas;
  std::map<std::pair<double, double>, const sweep::CaseResult*> cell;
  for (const sweep::CaseResult& c : m.cases) {
    const double ki = sweep::axis_number(m, c, "ki"), alpha = sweep::axis_number(m, c, "alpha");
    kis.insert(ki), alphas.insert(alpha);
    cell[{ki, alpha}] = &c;
  }
  md << "### " << title << "\n\nMotor share of the joint torque, sum abs(tau_m) / (sum abs(tau_m) + sum abs(tau_a)) (the cost in brackets); rows ki, columns alpha.\n\n| ki / alpha |";
  for (double a : alphas) md << " " << number(a) << " |";
  md << "\n|---|";
  for (std::size_t k = 0; k < alphas.size(); ++k) md << "---|";
  md << "\n";
  for (double ki : kis) {
    md << "| " << number(ki) << " |";
    for (double a : alphas) {
      const sweep::CaseResult* c = cell[{ki, a}];
      if (!c || c->status != sweep::CaseStatus::kOk) {
        md << " failed |";
        continue;
      }
      md << " " << number(motor_share(fs::path(dir) / "results" / c->name / "trajectory.csv"), "%.2f") << " ("
         << number(c->cost) << ") |";
    }
    md << "\n";
  }
  md << "\n";
}

void robustness_table(const sweep::MergedSweep& m, std::ostream& md) {
  struct Mode {
    int runs = 0, ok = 0, success = 0;
    double cost = 0.0, worst = 0.0;
    std::vector<double> errors;
  };
  std::map<std::string, Mode> modes;
  const auto it = std::find(m.axis_names.begin(), m.axis_names.end(), "run_mode");
  const std::size_t axis = static_cast<std::size_t>(it - m.axis_names.begin());
  for (const sweep::CaseResult& c : m.cases) {
    Mode& mode = modes[c.axis_values[axis]];
    ++mode.runs;
    if (c.status != sweep::CaseStatus::kOk) continue;
    ++mode.ok;
    mode.success += c.terminal_error < kSuccessRad;
    mode.cost += c.cost;
    mode.worst = std::max(mode.worst, c.terminal_error);
    mode.errors.push_back(c.terminal_error);
  }
  md << "### Robustness\n\n| run mode | runs | ran | success (abs(theta) < 0.01 at the end) | mean executed cost | median abs(theta) at the end | worst |\n"
        "|---|---|---|---|---|---|---|\n";
  for (auto& [name, mode] : modes) {
    std::sort(mode.errors.begin(), mode.errors.end());
    const double median = mode.errors.empty() ? sweep::kNoValue : mode.errors[mode.errors.size() / 2];
    md << "| " << name << " | " << mode.runs << " | " << mode.ok << " | " << mode.success << " of " << mode.ok << " ("
       << number(mode.ok ? 100.0 * mode.success / mode.ok : sweep::kNoValue, "%.0f") << " %) | "
       << number(mode.ok ? mode.cost / mode.ok : sweep::kNoValue) << " | " << number(median) << " | "
       << number(mode.worst) << " |\n";
  }
  md << "\n";
}

}  // namespace

void run_studies(const std::string& folder, std::ostream& log) {
  ensure_output_folder(folder);
  const std::string exe = planning_executable();
  std::ostringstream md;
  md << "## Results (hybrid-studio reproduce --studies)\n\n";
  for (const char* name : {"design_case1", "design_case2"}) {
    const sweep::MergedSweep m = run_study(name, folder, exe, log);
    design_table(m, (fs::path(folder) / name).string(),
                 std::string("Design, Case ") + (name[std::strlen(name) - 1]), md);
  }
  robustness_table(run_study("robustness", folder, exe, log), md);
  write_file_atomically(folder + "/studies.md", md.str());
  log << md.str() << "wrote " << folder << "/studies.md\n";
}

}  // namespace has
