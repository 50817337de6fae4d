#include "sim/control_law.h"

#include <algorithm>

namespace has {

Control plan_control(RunMode mode, const Trajectory& plan, int k, const State& x,
                     const ControlBounds& box) {
  const int last = plan.horizon() - 1;
  if (mode == RunMode::kOpenLoop) return plan.controls[std::min(k, last)];
  if (k <= last) return policy_control(plan, k, x, box);
  const Control u = plan.controls[last] + plan.gains[last] * (x - plan.states.back());
  return u.cwiseMax(box.lower).cwiseMin(box.upper);
}

Control mpc_control(const Trajectory& active, int since, const State& x, const ControlBounds& box) {
  return policy_control(active, std::clamp(since, 0, active.horizon() - 1), x, box);
}

MpcReplan mpc_replan(const OptimalControlProblem& task, const Trajectory& active, int k, int shift,
                     const State& x, int min_horizon_steps) {
  MpcReplan r{task, {}};
  r.problem.x0 = x;
  r.problem.horizon = std::max(task.horizon - k, std::min(std::max(1, min_horizon_steps), task.horizon));
  r.warm_start.resize(r.problem.horizon);
  for (int j = 0; j < r.problem.horizon; ++j)
    r.warm_start[j] = active.controls[std::min(j + shift, active.horizon() - 1)];
  // The horizon moves with the run: the re-plan's knot j is the task's knot k + j, so a
  // moving reference is followed from where it is now, r(t + j dt), not from its start
  // again. Past the task's last sample the reference holds it, as QuadraticCost does;
  // the terminal target (x_des, the reference's end) stays the task's.
  std::vector<State>& reference = r.problem.cost.x_ref;
  if (!reference.empty()) {
    const int from = std::clamp(k, 0, static_cast<int>(reference.size()) - 1);
    reference.erase(reference.begin(), reference.begin() + from);
  }
  return r;
}

IlqgOptions mpc_replan_options(const IlqgOptions& base, double mu, IlqgTermination reason) {
  IlqgOptions options = base;
  if (reason != IlqgTermination::kNoDescent) options.mu_initial = std::max(base.mu_initial, mu);
  return options;
}

}  // namespace has
