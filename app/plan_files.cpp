#include "app/plan_files.h"

#include <nlohmann/json.hpp>

#include "app/output_files.h"
#include "app/trajectory_csv.h"
#include "model/reference_dynamics.h"
#include "scenario/scenario_json.h"

namespace has {
namespace {

template <typename Vector>
nlohmann::json to_array(const Vector& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int k = 0; k < v.size(); ++k) a.push_back(v[k]);
  return a;
}

nlohmann::json starts_json(const PlanResult& result) {
  nlohmann::json starts = nlohmann::json::array();
  for (const StartReport& s : result.starts) {
    starts.push_back({{"start", s.label},
                      {"cost", s.cost},
                      {"iterations", s.iterations},
                      {"termination", std::string(to_string(s.termination))}});
  }
  return starts;
}

// The winning start's ILQG iterations over all its continuation stages.
int winning_iterations(const PlanResult& result) {
  for (const StartReport& s : result.starts) if (s.label == result.best_start) return s.iterations;
  return result.best.iterations;
}

}  // namespace

std::string plan_summary_json(const PlanOutcome& outcome) {
  const IlqgResult& best = outcome.result.best;
  const ControlTotals totals = control_totals(best.plan.controls);
  const QuadraticCost& cost = outcome.problem.cost;
  double control_cost = 0.0;
  for (const Control& u : best.plan.controls) control_cost += cost.running(u);
  nlohmann::json summary = {
      {"cost", best.cost},
      {"terminal_cost", cost.terminal(best.plan.states.back())},
      {"control_cost", control_cost},
      {"iterations", winning_iterations(outcome.result)},
      {"converged", is_converged(best.termination)},
      {"termination", std::string(to_string(best.termination))},
      {"solve_ms", outcome.result.total_ms},
      {"budget_exhausted", outcome.result.budget_exhausted},
      {"Um", totals.Um},
      {"Ua", totals.Ua},
      {"final_state", to_array(best.plan.states.back())},
      {"best_start", outcome.result.best_start},
      {"starts", starts_json(outcome.result)},
      {"cost_history", best.cost_history},
      {"settings", nlohmann::json::parse(scenario_to_json(outcome.scenario))}};
  return summary.dump(2) + "\n";
}

std::string planned_trajectory_csv(const std::vector<State>& states,
                                   const std::vector<Control>& controls, double dt,
                                   const PlantParameters& parameters) {
  std::vector<TrajectoryRow> rows;
  const int horizon = static_cast<int>(controls.size());
  for (int k = 0; k <= horizon; ++k) {
    TrajectoryRow row{k * dt, states[k], std::nullopt, joint_torques(parameters, states[k]),
                      std::nullopt};
    if (k < horizon) row.u = controls[k];
    rows.push_back(row);
  }
  return trajectory_csv(rows, false);
}

std::string plan_trajectory_csv(const PlanOutcome& outcome) {
  const Trajectory& plan = outcome.result.best.plan;
  return planned_trajectory_csv(plan.states, plan.controls, outcome.scenario.dt,
                                outcome.parameters);
}

void write_plan_files(const PlanOutcome& outcome, const std::string& folder) {
  ensure_output_folder(folder);
  write_file_atomically(folder + "/summary.json", plan_summary_json(outcome));
  write_file_atomically(folder + "/trajectory.csv", plan_trajectory_csv(outcome));
}

}  // namespace has
