#include "app/planning.h"

#include "engine/analytic_dynamics.h"
#include "engine/mujoco_dynamics.h"

namespace has {

ModelPtr load_scenario_model(const Scenario& scenario) {
  return load_ankle_model(scenario.model.empty() ? default_model_path() : scenario.model);
}

PlantParameters planning_parameters(const Scenario& scenario, const mjModel* m) {
  PlantParameters p = read_plant_parameters(m);
  p.slack = scenario.slack;
  return p;
}

OptimalControlProblem make_problem(const Scenario& scenario, const mjModel* m) {
  OptimalControlProblem problem;
  problem.x0 = scenario.x0;
  problem.horizon = scenario.horizon_steps();
  problem.cost.x_des = scenario.x_des;
  problem.cost.Wx = scenario.Wx;
  problem.cost.Wu = scenario.Wu;
  problem.cost.dt = scenario.dt;
  problem.bounds = read_control_bounds(m);
  problem.actuators = scenario.actuators;
  return problem;
}

std::unique_ptr<DynamicsModel> make_dynamics(const Scenario& scenario, const mjModel* m) {
  if (scenario.backend == Backend::kMujoco) return std::make_unique<MujocoDynamics>(m, scenario.dt);
  return std::make_unique<AnalyticDynamics>(planning_parameters(scenario, m), scenario.scheme,
                                            scenario.dt);
}

PlanOutcome run_plan(const Scenario& scenario, const mjModel* m, const EscapeOptions& escape,
                     const PlanHooks& hooks) {
  PlanOutcome outcome{scenario, planning_parameters(scenario, m), make_problem(scenario, m), {}};
  const std::unique_ptr<DynamicsModel> dynamics = make_dynamics(scenario, m);
  outcome.result = plan_best(*dynamics, outcome.problem, outcome.parameters.slack,
                             outcome.parameters.slack_width, escape, hooks);
  return outcome;
}

}  // namespace has
