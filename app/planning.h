// From a scenario file to a plan: the problem, the dynamics back-end and the solve,
// shared by the `plan` and `reproduce` commands (and later the studio).
#pragma once

#include <memory>
#include <string>

#include "ankle/best_optimum.h"
#include "ankle/dynamics_model.h"
#include "ankle/problem.h"
#include "model/ankle_model.h"
#include "scenario/scenario.h"

namespace has {

// The model a scenario names ("" = the shipped ankle), loaded and checked, and checked
// against the scenario (check_scenario_with_model). Throws ModelError.
ModelPtr load_scenario_model(const Scenario& scenario);

// Where the scenario and the model meet: empty, or the first problem as `field "...":`.
//  - dt against the fastest time constants: the explicit Euler step of eqs. (1) and (4)
//    multiplies P by (1 - dt Rp/Lp) and i by (1 - dt Rm/Lm) each step, which grows
//    without bound once dt >= 2 Lp/Rp or dt >= 2 Lm/Rm; checked for the planner's and
//    the simulated plant (the scenario's "plant" overrides);
//  - the pressures and the current of x0 and x_des within what the valves and the
//    motor can reach at rest: P in [0, max vv / Rp], i in [(vc + min vm) / Rm,
//    (vc + max vm) / Rm] (eqs. 1 and 4 with dP/dt = di/dt = 0 and the ctrlrange).
std::string check_scenario_with_model(const Scenario& scenario, const mjModel* m);

// The plant the planner uses: the MJCF's parameters with the scenario's slack law.
PlantParameters planning_parameters(const Scenario& scenario, const mjModel* m);

OptimalControlProblem make_problem(const Scenario& scenario, const mjModel* m);
std::unique_ptr<DynamicsModel> make_dynamics(const Scenario& scenario, const mjModel* m);

struct PlanOutcome {
  Scenario scenario;
  PlantParameters parameters;   // what the plan was made with
  OptimalControlProblem problem;
  PlanResult result;
};

// Empty when the plan is finite (cost, states, controls); otherwise why it is not,
// e.g. "the initial rollout is not finite". Such a plan is refused, never written.
std::string plan_finiteness_problem(const PlanResult& result);

// Plans the scenario with plan_best (escape.enabled = false: one start from zero).
PlanOutcome run_plan(const Scenario& scenario, const mjModel* m, const EscapeOptions& escape = {},
                     const PlanHooks& hooks = {});

}  // namespace has
