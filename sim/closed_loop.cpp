#include "sim/closed_loop.h"

#include <algorithm>
#include <cmath>

#include "model/ankle_model.h"

namespace has {
namespace {

// The control law of one run mode; MPC re-plans inside control().
class Controller {
 public:
  Controller(const OptimalControlProblem& problem, const Trajectory& plan, DynamicsModel& planner,
             const ClosedLoopSettings& settings)
      : problem_(problem), plan_(plan), planner_(planner), settings_(settings),
        box_(problem.effective_bounds()) {}

  Control control(int k, const State& x, ClosedLoopResult* stats) {
    if (settings_.mode == RunMode::kMpc) return mpc(k, x, stats);
    const int last = plan_.horizon() - 1;
    if (settings_.mode == RunMode::kOpenLoop) return plan_.controls[std::min(k, last)];
    if (k <= last) return policy_control(plan_, k, x, box_);
    // Past the horizon: the last gain around the final planned state.
    const Control u = plan_.controls[last] + plan_.gains[last] * (x - plan_.states.back());
    return u.cwiseMax(box_.lower).cwiseMin(box_.upper);
  }

 private:
  Control mpc(int k, const State& x, ClosedLoopResult* stats) {
    const int since = k - planned_at_;
    if (planned_at_ < 0 || since >= settings_.replan_every) replan(k, x, stats);
    return policy_control(plan_, k - planned_at_, x, box_);
  }

  // Shrinking, then receding horizon (ClosedLoopSettings::mpc_min_horizon_s), from
  // the current state, warm-started with the previous plan shifted by the steps since
  // it was made (its last control repeated where the new horizon reaches further).
  void replan(int k, const State& x, ClosedLoopResult* stats) {
    const int shift = planned_at_ < 0 ? 0 : k - planned_at_;
    const int minimum = std::max(1, static_cast<int>(std::lround(settings_.mpc_min_horizon_s / planner_.dt())));
    OptimalControlProblem from_here = problem_;
    from_here.x0 = x;
    from_here.horizon = std::max(problem_.horizon - k, std::min(minimum, problem_.horizon));
    std::vector<Control> warm(from_here.horizon);
    for (int j = 0; j < from_here.horizon; ++j) {
      warm[j] = plan_.controls[std::min(j + shift, plan_.horizon() - 1)];
    }
    const IlqgResult r = solve_ilqg(planner_, from_here, warm, settings_.mpc_ilqg);
    plan_ = r.plan;
    planned_at_ = k;
    ++stats->replans;
    stats->replan_ms_mean += r.solve_ms;
    stats->replan_ms_max = std::max(stats->replan_ms_max, r.solve_ms);
  }

  const OptimalControlProblem& problem_;
  Trajectory plan_;
  DynamicsModel& planner_;
  const ClosedLoopSettings& settings_;
  const ControlBounds box_;
  int planned_at_ = -1;
};

}  // namespace

ClosedLoopResult run_closed_loop(const mjModel* model, const OptimalControlProblem& problem,
                                 const Trajectory& plan, DynamicsModel& planner,
                                 const ClosedLoopSettings& settings, const StepObserver& observer) {
  ModelPtr sim(mj_copyModel(nullptr, model));
  if (settings.plant) write_plant_parameters(*settings.plant, sim.get());
  const double dt = planner.dt();
  sim->opt.timestep = dt;
  const PlantParameters simulated = read_plant_parameters(sim.get());
  DataPtr d(mj_makeData(sim.get()));
  write_state(sim.get(), problem.x0, d.get());

  ClosedLoopResult result;
  Controller controller(problem, plan, planner, settings);
  const int steps = static_cast<int>(std::lround(settings.duration_s / dt));
  for (int k = 0; k < steps; ++k) {
    ExecutedStep step;
    step.t = k * dt;
    step.x = read_state(sim.get(), d.get());
    step.u = controller.control(k, step.x, &result);
    step.torques = joint_torques(simulated, step.x);
    step.disturbance = settings.disturbance.torque_at(step.t);
    for (int j = 0; j < kControlDim; ++j) d->ctrl[j] = step.u[j];
    d->qfrc_applied[0] = step.disturbance;
    if (observer) {
      mj_forward(sim.get(), d.get());  // kinematics of the state at t, for drawing
      observer(d.get(), step);
    }
    mj_step(sim.get(), d.get());
    result.steps.push_back(step);
  }
  result.final_state = read_state(sim.get(), d.get());
  result.final_time = steps * dt;
  if (result.replans > 0) result.replan_ms_mean /= result.replans;
  return result;
}

}  // namespace has
