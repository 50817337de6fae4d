#include "app/reproduce.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/output_files.h"
#include "app/plan_files.h"
#include "app/planning.h"
#include "app/reproduce_figures.h"
#include "app/tracking_figure.h"

namespace has {
namespace {

// Table III of the paper: the hybrid's totals.
struct PaperTotals {
  double Um, Ua;
};
const std::map<int, PaperTotals> kTableThree = {{1, {106.0, 32.3}}, {2, {110.9, 64.8}}};

// A plan is said to reach the target when it ends this close (rad, rad/s).
constexpr double kReachTheta = 0.01;
constexpr double kReachOmega = 0.02;

bool reaches(const State& x) {
  return std::abs(x[kTheta]) < kReachTheta && std::abs(x[kOmega]) < kReachOmega;
}

std::string run_folder(int which, ActuatorSet set) {
  return "case" + std::to_string(which) + "_" + std::string(to_string(set));
}

std::string fixed(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

std::string scientific(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

std::vector<ReproducedRun> plan_six_runs(const mjModel* m, std::ostream& log) {
  std::vector<ReproducedRun> runs;
  for (int which : {1, 2}) {
    for (ActuatorSet set : {ActuatorSet::kMotorOnly, ActuatorSet::kPneumaticOnly, ActuatorSet::kHybrid}) {
      Scenario s = paper_case(which);
      s.actuators = set;
      s.name = run_folder(which, set);
      EscapeOptions single;
      single.enabled = false;
      runs.push_back({which, set, run_plan(s, m), run_plan(s, m, single)});
      const IlqgResult& best = runs.back().plan.result.best;
      log << "  " << s.name << ": cost " << scientific(best.cost) << ", theta_N "
          << fixed(best.plan.states.back()[kTheta], 4) << ", "
          << fixed(runs.back().plan.result.total_ms, 1) << " ms\n";
    }
  }
  return runs;
}

std::string table_three_markdown(const std::vector<ReproducedRun>& runs) {
  std::ostringstream md;
  md << "# Table III: total control signals of the hybrid\n\n"
     << "| | paper Um | ours Um | paper Ua | ours Ua |\n|---|---|---|---|---|\n";
  for (const ReproducedRun& r : runs) {
    if (r.set != ActuatorSet::kHybrid) continue;
    const ControlTotals t = control_totals(r.plan.result.best.plan.controls);
    const PaperTotals& p = kTableThree.at(r.which);
    md << "| Case " << r.which << " | " << fixed(p.Um, 1) << " | " << fixed(t.Um, 1) << " | "
       << fixed(p.Ua, 1) << " | " << fixed(t.Ua, 1) << " |\n";
  }
  md << "\n# All six runs\n\n"
     << "| run | cost | theta_N | omega_N | reaches | Um | Ua | best start |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const ReproducedRun& r : runs) {
    const IlqgResult& best = r.plan.result.best;
    const State& xn = best.plan.states.back();
    const ControlTotals t = control_totals(best.plan.controls);
    md << "| " << run_folder(r.which, r.set) << " | " << scientific(best.cost) << " | "
       << fixed(xn[kTheta], 4) << " | " << fixed(xn[kOmega], 4) << " | "
       << (reaches(xn) ? "yes" : "no") << " | " << fixed(t.Um, 1) << " | " << fixed(t.Ua, 1)
       << " | " << r.plan.result.best_start << " |\n";
  }
  md << "\n'reaches': |theta_N| < " << kReachTheta << " rad and |omega_N| < " << kReachOmega
     << " rad/s.\n";
  return md.str();
}

std::string escape_gain_markdown(const std::vector<ReproducedRun>& runs) {
  std::ostringstream md;
  md << "# The escape from poor optima against one start from zero\n\n"
     << "| run | cost, one start | theta_N, one start | cost, default plan | theta_N, default | "
        "gain | ms, one start | ms, default |\n|---|---|---|---|---|---|---|---|\n";
  for (const ReproducedRun& r : runs) {
    const IlqgResult& one = r.single_start.result.best;
    const IlqgResult& best = r.plan.result.best;
    md << "| " << run_folder(r.which, r.set) << " | " << scientific(one.cost) << " | "
       << fixed(one.plan.states.back()[kTheta], 4) << " | " << scientific(best.cost) << " | "
       << fixed(best.plan.states.back()[kTheta], 4) << " | " << fixed(one.cost / best.cost, 1)
       << "x | " << fixed(r.single_start.result.total_ms, 1) << " | "
       << fixed(r.plan.result.total_ms, 1) << " |\n";
  }
  return md.str();
}

// Mean |log(ours / paper)| over the four numbers of Table III (0 = exact match).
double table_three_misfit(const std::map<int, ControlTotals>& ours) {
  double sum = 0.0;
  for (const auto& [which, paper] : kTableThree) {
    const ControlTotals& t = ours.at(which);
    sum += std::abs(std::log(std::max(t.Um, 1e-3) / paper.Um)) +
           std::abs(std::log(std::max(t.Ua, 1e-3) / paper.Ua));
  }
  return sum / 4.0;
}

std::string weight_order_markdown(const mjModel* m, nlohmann::json* record, std::ostream& log) {
  const std::vector<std::pair<std::string, Control>> candidates = {
      {"as printed (vv1 1e-4)", Control(1e-4, 0.1, 0.1)},
      {"vv2 1e-4", Control(0.1, 1e-4, 0.1)},
      {"motor 1e-4 (default)", Control(0.1, 0.1, 1e-4)}};
  std::ostringstream md;
  md << "# Which order of the printed Wu = diag(0.0001, 0.1, 0.1) fits Table III\n\n"
     << "Hybrid, default plan. Misfit: mean |log(ours/paper)| over Um and Ua of both cases.\n\n"
     << "| Wu (vv1, vv2, vm) | Case 1 Um | Case 1 Ua | Case 2 Um | Case 2 Ua | misfit |\n"
     << "|---|---|---|---|---|---|\n"
     << "| paper | 106.0 | 32.3 | 110.9 | 64.8 | 0 |\n";
  for (const auto& [label, wu] : candidates) {
    std::map<int, ControlTotals> totals;
    for (int which : {1, 2}) {
      Scenario s = paper_case(which);
      s.Wu = wu;
      totals[which] = control_totals(run_plan(s, m).result.best.plan.controls);
    }
    const double misfit = table_three_misfit(totals);
    md << "| " << label << " | " << fixed(totals[1].Um, 1) << " | " << fixed(totals[1].Ua, 1)
       << " | " << fixed(totals[2].Um, 1) << " | " << fixed(totals[2].Ua, 1) << " | "
       << fixed(misfit, 2) << " |\n";
    (*record)[label] = {{"Wu", {wu[0], wu[1], wu[2]}}, {"case1", {{"Um", totals[1].Um}, {"Ua", totals[1].Ua}}},
                        {"case2", {{"Um", totals[2].Um}, {"Ua", totals[2].Ua}}}, {"misfit", misfit}};
    log << "  Wu " << label << ": misfit " << fixed(misfit, 2) << "\n";
  }
  return md.str();
}

// The hybrid runs' spectra figures: the planned angle against the target's (the
// point-to-point task's constant reference), the torques, their spectra.
void draw_spectra(const std::vector<ReproducedRun>& runs, const std::string& folder) {
  for (const ReproducedRun& r : runs) {
    if (r.set != ActuatorSet::kHybrid) continue;
    const std::vector<State>& states = r.plan.result.best.plan.states;
    TrackingSeries series{r.plan.scenario.dt, {}, {}, torque_series(states, r.plan.parameters)};
    for (const State& x : states) {
      series.theta.push_back(x[kTheta]);
      series.reference.push_back(r.plan.scenario.x_des[kTheta]);
    }
    const std::string name = run_folder(r.which, r.set);
    write_tracking_figure(folder + "/spectra_" + name + ".png", series,
                          outcome_spectra(r.plan), name + ": the plan's angle, torques and their spectra");
  }
}

}  // namespace

void reproduce_paper(const std::string& folder, std::ostream& log) {
  ensure_output_folder(folder);
  const ModelPtr m = load_scenario_model(paper_case(1));
  log << "planning the six runs of the paper\n";
  const std::vector<ReproducedRun> runs = plan_six_runs(m.get(), log);
  nlohmann::json record;
  for (const ReproducedRun& r : runs) {
    write_plan_files(r.plan, folder + "/" + run_folder(r.which, r.set));
    record["runs"][run_folder(r.which, r.set)] = nlohmann::json::parse(plan_summary_json(r.plan));
  }
  write_file_atomically(folder + "/table3.md", table_three_markdown(runs));
  write_file_atomically(folder + "/escape_gain.md", escape_gain_markdown(runs));
  log << "comparing the orders of the printed control weight\n";
  write_file_atomically(folder + "/weight_orders.md",
                        weight_order_markdown(m.get(), &record["weight_orders"], log));
  log << "drawing Fig. 3 and Fig. 4\n";
  draw_phase_planes(runs, folder + "/fig3_phase_planes.png");
  draw_time_courses(runs, folder + "/fig4_time_courses.png");
  log << "drawing the hybrid runs' torque spectra\n";
  draw_spectra(runs, folder);
  write_file_atomically(folder + "/reproduce.json", record.dump(2) + "\n");
  log << "wrote " << folder << "\n";
}

}  // namespace has
