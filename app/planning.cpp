#include "app/planning.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ankle/analytic_dynamics.h"
#include "ankle/mujoco_dynamics.h"

namespace has {
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

// dt < 2 L/R, the explicit Euler stability bound of dx/dt = -(R/L) x.
std::string check_step(const char* equation, const char* L, double l, const char* R, double r,
                       double dt, const std::string& which) {
  if (r <= 0.0 || dt < 2.0 * l / r) return {};
  return std::string("field \"dt\": ") + number(dt) + " s is not below 2 " + L + "/" + R + " = " +
         number(2.0 * l / r) + " s of the " + which + ": the explicit Euler step of " + equation +
         " is unstable (use a smaller dt, or a larger " + L + ")";
}

std::string check_steps(const PlantParameters& p, double dt, const std::string& which) {
  std::string problem = check_step("eq. (4)", "Lm", p.Lm, "Rm", p.Rm, dt, which);
  if (problem.empty()) problem = check_step("eq. (1)", "Lp", p.Lp, "Rp", p.Rp, dt, which);
  return problem;
}

std::string check_state_in_reach(const char* name, const State& x, const PlantParameters& p,
                                 const ControlBounds& box) {
  const std::string field = std::string("field \"") + name + "\": ";
  const double p_max = std::max(box.upper[kValve1], box.upper[kValve2]) / p.Rp;
  for (int k : {kP1, kP2}) {
    if (x[k] < 0.0 || x[k] > p_max * (1.0 + 1e-12))
      return field + "pressure P" + std::to_string(k - kP1 + 1) + " = " + number(x[k]) +
             " is outside [0, " + number(p_max) + "], what the valves reach (max vv / Rp)";
  }
  const double i_lo = (p.vc + box.lower[kMotor]) / p.Rm, i_hi = (p.vc + box.upper[kMotor]) / p.Rm;
  const double slack = 1e-12 * std::max(std::abs(i_lo), std::abs(i_hi));
  if (x[kCurrent] < std::min(i_lo, i_hi) - slack || x[kCurrent] > std::max(i_lo, i_hi) + slack)
    return field + "current i = " + number(x[kCurrent]) + " is outside [" +
           number(std::min(i_lo, i_hi)) + ", " + number(std::max(i_lo, i_hi)) +
           "], what the motor reaches ((vc + vm) / Rm)";
  return {};
}

bool all_finite(const std::vector<State>& v) {
  for (const State& x : v) if (!x.allFinite()) return false;
  return true;
}

bool all_finite(const std::vector<Control>& v) {
  for (const Control& u : v) if (!u.allFinite()) return false;
  return true;
}

}  // namespace

ModelPtr load_scenario_model(const Scenario& scenario) {
  const std::string path = scenario.model.empty() ? default_model_path() : scenario.model;
  ModelPtr m = load_ankle_model(path);
  if (const std::string problem = check_scenario_with_model(scenario, m.get()); !problem.empty())
    throw ModelError("scenario" + (scenario.name.empty() ? std::string() : " \"" + scenario.name + "\"") +
                     " with model " + path + ": " + problem);
  return m;
}

std::string check_scenario_with_model(const Scenario& scenario, const mjModel* m) {
  const PlantParameters planner = read_plant_parameters(m);
  const ControlBounds box = read_control_bounds(m);
  for (const auto& problem :
       {check_steps(planner, scenario.dt, "model"),
        check_steps(simulated_plant(planner, scenario.run), scenario.dt, "simulated plant (\"plant\")"),
        check_state_in_reach("x0", scenario.x0, planner, box),
        check_state_in_reach("x_des", scenario.x_des, planner, box)}) {
    if (!problem.empty()) return problem;
  }
  return {};
}

std::string plan_finiteness_problem(const PlanResult& result) {
  const IlqgResult& best = result.best;
  if (best.termination == IlqgTermination::kNonFiniteStart)
    return "the initial rollout is not finite (the plant diverges from x0 within the horizon)";
  if (!std::isfinite(best.cost)) return "the plan's cost is not finite";
  if (!all_finite(best.plan.states)) return "the plan's states are not finite";
  if (!all_finite(best.plan.controls)) return "the plan's controls are not finite";
  return {};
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
  // Tracking: the running term pulls towards the reference at every knot, and the
  // terminal term towards its end (a moving reference has no other target).
  problem.cost.Wx_run = scenario.Wx_run;
  problem.cost.x_ref = reference_states(scenario.reference, scenario.x_des, scenario.dt, problem.horizon);
  if (!problem.cost.x_ref.empty()) problem.cost.x_des = problem.cost.x_ref.back();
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
