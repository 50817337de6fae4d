// Running a plan on the MuJoCo plant (the MJCF with its callbacks), in one of the
// three run modes, with an optional disturbance and an optional model mismatch (the
// simulated plant's parameters differ from the planner's).
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <mujoco/mujoco.h>

#include "ankle/dynamics_model.h"
#include "ankle/ilqg.h"
#include "ankle/problem.h"
#include "ankle/trajectory.h"
#include "model/reference_dynamics.h"
#include "sim/control_law.h"
#include "sim/disturbance.h"
#include "sim/run_mode.h"

namespace has {

struct ClosedLoopSettings {
  RunMode mode = RunMode::kFeedback;
  double duration_s = 1.5;      // may exceed the plan: see run_closed_loop
  int replan_every = 1;         // MPC: re-plan every this many control steps
  // MPC horizon: the task's end (the plan's horizon) while it is at least this far
  // ahead, then this far ahead, receding. A reaching task keeps its deadline, and the
  // joint is held at the target afterwards.
  double mpc_min_horizon_s = 0.5;
  // MPC: each re-plan is a few ILQG iterations from the shifted previous plan (a
  // real-time iteration scheme): it re-plans every step, so it need not converge in one.
  IlqgOptions mpc_ilqg = [] {
    IlqgOptions o;
    o.max_iterations = 5;
    o.cost_tolerance = 1e-6;
    return o;
  }();
  Disturbance disturbance;
  std::optional<PlantParameters> plant;  // the simulated plant; default: the model's own
  // MPC: sees each re-plan as it was solved (its problem, warm start and solver
  // options) and its result, e.g. to solve the same re-plans again with other settings.
  std::function<void(const MpcReplan&, const IlqgOptions&, const IlqgResult&)> on_replan;
};

struct ExecutedStep {
  double t = 0.0;
  State x;                 // state at t
  Control u;               // control applied over [t, t + dt)
  JointTorques torques;    // at x
  double disturbance = 0.0;
};

struct ClosedLoopResult {
  std::vector<ExecutedStep> steps;
  State final_state;
  double final_time = 0.0;
  int replans = 0;          // MPC re-plans
  double replan_ms_mean = 0.0, replan_ms_max = 0.0;
};

// Called after each control step with the simulation data (for rendering).
using StepObserver = std::function<void(const mjData*, const ExecutedStep&)>;

// Simulates `duration_s` at the plan's dt, starting from problem.x0. Past the plan's
// horizon, open loop holds the last control and the feedback policy its last gain
// around the final planned state; MPC keeps re-planning. MPC plans with `planner`
// (the planner's model, which may differ from the simulated plant).
ClosedLoopResult run_closed_loop(const mjModel* model, const OptimalControlProblem& problem,
                                 const Trajectory& plan, DynamicsModel& planner,
                                 const ClosedLoopSettings& settings,
                                 const StepObserver& observer = {});

}  // namespace has
