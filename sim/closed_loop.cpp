#include "sim/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "engine/thread_pool.h"
#include "model/ankle_model.h"
#include "sim/control_law.h"

namespace has {
namespace {

// One run: the control law of sim/control_law.h, with MPC re-planning in control().
class Controller {
 public:
  Controller(const OptimalControlProblem& problem, const Trajectory& plan, DynamicsModel& planner,
             const ClosedLoopSettings& settings)
      : problem_(problem), plan_(plan), planner_(planner), settings_(settings),
        box_(problem.effective_bounds()), base_options_(settings.mpc_ilqg) {
    // MuJoCo's derivatives and trials on two cores (IlqgOptions::pool), unless the
    // caller chose a pool.
    if (!base_options_.pool) base_options_.pool = &ThreadPool::shared();
    // Re-planning every step, the loop applies each re-plan's first control at the
    // re-plan's own x0 (mpc_control at 0 steps since), where the gains add nothing:
    // the final backward pass that forms them is skipped. The studio's asynchronous
    // MPC follows a plan between answers, with its gains.
    if (settings.replan_every == 1) base_options_.final_gains = false;
    replan_options_ = base_options_;
  }

  Control control(int k, const State& x, ClosedLoopResult* stats) {
    if (settings_.mode != RunMode::kMpc) return plan_control(settings_.mode, plan_, k, x, box_);
    if (planned_at_ < 0 || k - planned_at_ >= settings_.replan_every) replan(k, x, stats);
    return mpc_control(plan_, k - planned_at_, x, box_);
  }

 private:
  void replan(int k, const State& x, ClosedLoopResult* stats) {
    const int shift = planned_at_ < 0 ? 0 : k - planned_at_;
    const int minimum = static_cast<int>(std::lround(settings_.mpc_min_horizon_s / planner_.dt()));
    const MpcReplan next = mpc_replan(problem_, plan_, k, shift, x, minimum);
    IlqgResult r = solve_ilqg(planner_, next.problem, next.warm_start, replan_options_, &workspace_);
    if (settings_.on_replan) settings_.on_replan(next, replan_options_, r);
    replan_options_ = mpc_replan_options(base_options_, r.mu, r.termination);
    plan_ = std::move(r.plan);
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
  IlqgOptions base_options_;    // the settings' MPC solver options, with the pool
  IlqgOptions replan_options_;  // the next re-plan's: base_options_ with the carried mu
  int planned_at_ = -1;
  IlqgWorkspace workspace_;  // the solver's vectors, kept from one re-plan to the next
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
