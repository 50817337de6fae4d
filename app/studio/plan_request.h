// From the studio's settings to a PlanRequest for a planner thread: the problem and the
// dynamics back-end of app/planning.h, plus the planner options the panel offers that a
// scenario file does not hold (they are studio state, not part of the task).
#pragma once

#include <string>

#include <mujoco/mujoco.h>

#include "ankle/planner_thread.h"
#include "model/ankle_model.h"
#include "scenario/scenario.h"

namespace has::studio {

struct PlannerOptions {
  bool escape = true;          // plan_best's escape from poor optima; off: one solve from zero
  int max_iterations = IlqgOptions{}.max_iterations;  // ILQG iterations of the final stage
  bool auto_replan = true;     // post a request whenever a planning setting changes
  // Plan with the edited plant (the scenario's "plant" overrides) instead of the MJCF's
  // own parameters. Off, the default, is what `record` does: the overrides are a model
  // mismatch the planner does not know about.
  bool plan_with_plant = false;
};

// The model the planner sees: a copy of `model` with the overrides when
// options.plan_with_plant, else a plain copy.
ModelPtr planner_model(const mjModel* model, const Scenario& settings, const PlannerOptions& options);

// The request of the main plan from settings.x0 (or of one actuator set for the
// comparison: pass the set in `actuators`).
PlanRequest make_plan_request(const Scenario& settings, const mjModel* planner_model,
                              const PlannerOptions& options);

// True when the two settings ask for the same plan: the fields the planner reads (the
// plant overrides only when it plans with them), compared bit for bit.
bool same_plan_settings(const Scenario& a, const Scenario& b, const PlannerOptions& options);

}  // namespace has::studio
