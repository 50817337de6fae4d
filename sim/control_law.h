// The control law of the three run modes, one control step at a time: the one
// implementation that run_closed_loop (batch: record, screenshot, tests) and the
// studio's LiveSimulation (live, with its planner on a thread) both apply.
//   open loop  the plan's control k; past the horizon, its last control
//   feedback   the ILQG policy u_k + L_k (x - x_k), clamped to the box; past the
//              horizon the last gain around the final planned state
//   MPC        the policy of the newest plan at the steps since it was made (its last
//              step once those run past its horizon); mpc_replan is its re-plan,
//              mpc_replan_options the re-plan's solver settings
#pragma once

#include <vector>

#include "ankle/ilqg.h"
#include "ankle/problem.h"
#include "ankle/trajectory.h"
#include "sim/run_mode.h"

namespace has {

// The control of open loop or feedback at step k of the main plan.
Control plan_control(RunMode mode, const Trajectory& plan, int k, const State& x,
                     const ControlBounds& box);

// MPC: the control of `active`, made `since` steps ago (clamped to its horizon).
Control mpc_control(const Trajectory& active, int since, const State& x, const ControlBounds& box);

// The re-plan at step k from x: the task's horizon shrinking to its deadline while at
// least `min_horizon_steps` remain, then that many steps, receding; warm-started with
// `active` shifted by `shift` steps (the steps since it was made), its last control
// repeated where the new horizon reaches further. A tracking task's reference moves
// with the horizon: the re-plan's r_j is the task's r_{k+j} (its last sample held past
// its end), so that at t = k dt the plan follows r(t + j dt).
struct MpcReplan {
  OptimalControlProblem problem;
  std::vector<Control> warm_start;
};
MpcReplan mpc_replan(const OptimalControlProblem& task, const Trajectory& active, int k, int shift,
                     const State& x, int min_horizon_steps);

// The solver settings of a re-plan after one that stopped with regularisation `mu` for
// `reason` (IlqgResult::mu, ::termination). A re-plan continues the last one's solve
// from its shifted plan, so it continues its mu too, never below base.mu_initial: at a
// kink of the hard slack law a re-plan that started from mu_initial every time spent
// its iterations raising mu again (docs/benchmarks.md). After kNoDescent (mu went past
// mu_max) it starts afresh from base.
IlqgOptions mpc_replan_options(const IlqgOptions& base, double mu, IlqgTermination reason);

}  // namespace has
