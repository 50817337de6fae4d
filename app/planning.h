// From a scenario file to a plan: the problem, the dynamics back-end and the solve,
// shared by the `plan` and `reproduce` commands (and later the studio).
#pragma once

#include <memory>
#include <string>

#include "engine/best_optimum.h"
#include "engine/dynamics_model.h"
#include "engine/problem.h"
#include "model/ankle_model.h"
#include "scenario/scenario.h"

namespace has {

// The model a scenario names ("" = the shipped ankle), loaded and checked.
ModelPtr load_scenario_model(const Scenario& scenario);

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

// Plans the scenario with plan_best (escape.enabled = false: one start from zero).
PlanOutcome run_plan(const Scenario& scenario, const mjModel* m, const EscapeOptions& escape = {},
                     const PlanHooks& hooks = {});

}  // namespace has
