#include "app/plan_files.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>

#include "app/output_files.h"
#include "app/plan_spectra.h"
#include "app/trajectory_csv.h"
#include "files/atomic_file.h"
#include "files/atomic_folder.h"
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
    nlohmann::json stages = nlohmann::json::array();
    for (const engine::StageReport& st : s.stages) {
      stages.push_back({{"width", st.parameter},
                        {"cost", st.cost},
                        {"iterations", st.iterations},
                        {"termination", std::string(to_string(st.termination))}});
    }
    starts.push_back({{"start", s.label},
                      {"cost", s.cost},
                      {"iterations", s.iterations},
                      {"termination", std::string(to_string(s.termination))},
                      {"stages", std::move(stages)}});
    if (!s.joined.empty()) starts.back()["joined"] = s.joined;
  }
  return starts;
}

// The winning start's ILQG iterations over all its continuation stages.
int winning_iterations(const PlanResult& result) {
  for (const StartReport& s : result.starts) if (s.label == result.best_start) return s.iterations;
  return result.best.iterations;
}

const std::vector<std::string> kPlanFileNames = {"summary.json", "trajectory.csv", "spectra.csv"};
// Drawn from the three by `hybrid-studio figure`: it may stand in the folder, and a new
// plan takes it away with the old set it was drawn from.
const std::vector<std::string> kDerivedFileNames = {std::string(kPlanFigureName)};

std::vector<std::string> allowed_names() {
  std::vector<std::string> names = kPlanFileNames;
  names.insert(names.end(), kDerivedFileNames.begin(), kDerivedFileNames.end());
  return names;
}

// nlohmann writes NaN and inf as null, which reads back as something else: a summary
// that holds one is refused, naming the key, rather than written.
void check_finite_numbers(const nlohmann::json& j, const std::string& where) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    throw OutputError("summary.json: " + where +
                      " is not finite; a plan that is not finite is not written");
  if (j.is_object()) {
    for (const auto& item : j.items()) check_finite_numbers(item.value(), where + "." + item.key());
  }
  if (j.is_array()) {
    for (std::size_t k = 0; k < j.size(); ++k)
      check_finite_numbers(j[k], where + "[" + std::to_string(k) + "]");
  }
}

[[noreturn]] void throw_output_error(const std::string& folder, const files::FileError& e) {
  throw OutputError("cannot write the plan into " + folder + ": " + e.path() + ": " + e.step() +
                    ": " + std::strerror(e.error()));
}

}  // namespace

void ensure_plan_folder(const std::string& folder) {
  ensure_output_folder(folder);
  if (const auto foreign = files::foreign_entries(folder, allowed_names()); !foreign.empty())
    throw OutputError("cannot write the plan into " + folder + ": it holds \"" + foreign.front() +
                      "\"; a plan folder holds only summary.json, trajectory.csv and spectra.csv, "
                      "which are replaced together, and their figure " + std::string(kPlanFigureName) +
                      ", so give the plan a folder of its own");
}

std::string plan_summary_json(const PlanOutcome& outcome) {
  const IlqgResult& best = outcome.result.best;
  const ControlTotals totals = control_totals(best.plan.controls);
  const QuadraticCost& cost = outcome.problem.cost;
  double control_cost = 0.0;
  for (const Control& u : best.plan.controls) control_cost += cost.control_term(u);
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
      {"spectra", spectra_summary(outcome_spectra(outcome))},
      {"settings", nlohmann::json::parse(scenario_to_json(outcome.scenario))}};
  if (outcome.problem.tracks()) {
    const std::vector<State>& states = best.plan.states;
    summary["tracking"] = {
        {"reference", std::string(to_string(outcome.scenario.reference.kind))},
        {"rms_theta_rad", tracking_rms(outcome.problem, states, kTheta)},
        {"rms_omega_rad_s", tracking_rms(outcome.problem, states, kOmega)},
        {"running_state_cost", tracking_cost(outcome.problem, states)}};
  }
  check_finite_numbers(summary, "summary");
  return summary.dump(2) + "\n";
}

std::string planned_trajectory_csv(const std::vector<State>& states,
                                   const std::vector<Control>& controls, double dt,
                                   const PlantParameters& parameters,
                                   const ReferenceColumns* reference) {
  std::vector<TrajectoryRow> rows;
  const int horizon = static_cast<int>(controls.size());
  for (int k = 0; k <= horizon; ++k) {
    TrajectoryRow row{k * dt, states[k], std::nullopt, joint_torques(parameters, states[k]),
                      std::nullopt};
    if (k < horizon) row.u = controls[k];
    rows.push_back(row);
  }
  return trajectory_csv(rows, false, reference);
}

std::string plan_trajectory_csv(const PlanOutcome& outcome) {
  const Trajectory& plan = outcome.result.best.plan;
  if (!outcome.problem.tracks())
    return planned_trajectory_csv(plan.states, plan.controls, outcome.scenario.dt, outcome.parameters);
  // The reference the running cost pulled towards, knot by knot (x_des where the
  // reference is constant).
  ReferenceColumns reference;
  for (std::size_t k = 0; k < plan.states.size(); ++k) {
    const State& r = outcome.problem.cost.reference(static_cast<int>(k));
    reference.theta.push_back(r[kTheta]);
    reference.omega.push_back(r[kOmega]);
  }
  return planned_trajectory_csv(plan.states, plan.controls, outcome.scenario.dt, outcome.parameters,
                                &reference);
}

PlanSpectra outcome_spectra(const PlanOutcome& outcome) {
  return plan_spectra(outcome.result.best.plan.states, outcome.scenario.dt, outcome.parameters);
}

std::string plan_spectra_csv(const PlanOutcome& outcome) {
  return spectra_csv(outcome_spectra(outcome).spectra);
}

void write_plan_files(const PlanOutcome& outcome, const std::string& folder) {
  ensure_plan_folder(folder);
  const std::vector<files::NamedContent> plan_files = {
      {kPlanFileNames[0], plan_summary_json(outcome)},
      {kPlanFileNames[1], plan_trajectory_csv(outcome)},
      {kPlanFileNames[2], plan_spectra_csv(outcome)}};
  try {
    files::replace_folder_files(folder, plan_files, kDerivedFileNames);
  } catch (const files::FileError& e) {
    throw_output_error(folder, e);
  }
}

}  // namespace has
