// MPC on a moving reference (issue 11 item 4): the re-plan at t = k dt follows
// r(t + j dt), its horizon shifting with the run (sim/control_law.h, mpc_replan). The
// closed loop of run_closed_loop on the MuJoCo plant against the same re-plans with
// the reference left at its start, r(j dt), which is what the re-plan did before.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "ankle/analytic_dynamics.h"
#include "model/ankle_model.h"
#include "sim/closed_loop.h"
#include "sim/control_law.h"

namespace has {
namespace {

constexpr double kDt = 0.01;

// Three periods of theta_r = 0.2 sin(2 pi t) (1 Hz, well inside the hybrid's reach: the
// tracking test of tests/engine follows 0.3 rad at 1.2 Hz), from the reference's own
// start, with the gait task's weights (assets/scenarios/gait_tracking.json), the
// hybrid and the hard slack law, planned on the MuJoCo scheme as the plant steps.
struct SineTask {
  ModelPtr model = load_ankle_model(default_model_path());
  AnalyticDynamics planner{read_plant_parameters(model.get()), DiscreteScheme::kMujocoEuler, kDt};
  OptimalControlProblem problem = [] {
    OptimalControlProblem p;
    p.horizon = 300;
    const double w = 2.0 * std::numbers::pi;
    for (int k = 0; k <= p.horizon; ++k) {
      const double t = k * kDt;
      p.cost.x_ref.push_back(State(0.2 * std::sin(w * t), 0.2 * w * std::cos(w * t), 0.0, 0.0, 0.0));
    }
    p.x0 = p.cost.x_ref.front();
    p.cost.x_des = p.cost.x_ref.back();
    p.cost.Wx = State(100, 20, 0, 0, 0);
    p.cost.Wu = Control(0.1, 0.1, 1e-4);
    p.cost.Wx_run = State(200, 0.5, 0, 0, 0);
    return p;
  }();
  Trajectory plan = solve_ilqg(planner, problem, std::vector<Control>(problem.horizon, Control::Zero())).plan;
  ClosedLoopSettings settings = [] {
    ClosedLoopSettings s;
    s.mode = RunMode::kMpc;
    s.duration_s = 3.0;
    return s;
  }();
};

// The RMS over the run of theta - theta_r at the executed steps and the final state.
double run_rms(const OptimalControlProblem& problem, const std::vector<ExecutedStep>& steps, const State& last) {
  std::vector<State> states;
  for (const ExecutedStep& s : steps) states.push_back(s.x);
  states.push_back(last);
  return tracking_rms(problem, states, kTheta);
}

// The same MPC (a re-plan every step, the same solver settings and horizon rule) with
// every re-plan's reference put back to the task's first samples: r(j dt) at t = k dt.
// The plant is the planner's own model: the MuJoCo scheme, which steps as MuJoCo does
// to 4.5e-15 over 150 steps (tests/model), far below anything compared here.
double unshifted_rms(SineTask& task) {
  const int minimum = static_cast<int>(std::lround(task.settings.mpc_min_horizon_s / kDt));
  const ControlBounds box = task.problem.effective_bounds();
  const int steps = static_cast<int>(std::lround(task.settings.duration_s / kDt));
  std::unique_ptr<DynamicsModel> plant = task.planner.clone_model();
  Trajectory active = task.plan;
  State x = task.problem.x0;
  std::vector<State> states{x};
  for (int k = 0; k < steps; ++k) {
    MpcReplan next = mpc_replan(task.problem, active, k, k == 0 ? 0 : 1, x, minimum);
    next.problem.cost.x_ref = task.problem.cost.x_ref;  // the reference from its start again
    active = solve_ilqg(task.planner, next.problem, next.warm_start, task.settings.mpc_ilqg).plan;
    x = plant->step(x, mpc_control(active, 0, x, box));
    states.push_back(x);
  }
  return tracking_rms(task.problem, states, kTheta);
}

// With the horizon shifting, MPC follows the sine from where it is; with the reference
// left at its start, each re-plan chases r(0..) from wherever the run is, a phase error
// that grows with t, and the loop lags the sine by a large part of its amplitude.
// "Well below": under half. The factor is not fitted: the unshifted error is of the
// order of the amplitude (0.2 rad; a sine against itself a quarter period late differs
// by 0.2 rad RMS), the shifted one of the plan's own (its tracking limit, a few
// hundredths at most here), so half leaves room on both sides. A re-plan that shifted the
// reference by the wrong amount (the warm start's shift, 1, or 2k) would lag or lead the
// sine as the unshifted one does and fail too.
TEST(MpcTracking, ShiftingTheReferenceWithTheHorizonTracksASineFarBetter) {
  SineTask task;
  const double plan_rms = tracking_rms(task.problem, task.plan.states, kTheta);
  const ClosedLoopResult shifted = run_closed_loop(task.model.get(), task.problem, task.plan, task.planner, task.settings);
  ASSERT_EQ(shifted.replans, 300);
  const double shifted_rms = run_rms(task.problem, shifted.steps, shifted.final_state);
  const double unshifted = unshifted_rms(task);
  std::printf("theta RMS error over 3 periods: plan %.4f rad, MPC shifted %.4f, unshifted %.4f\n", plan_rms,
              shifted_rms, unshifted);
  EXPECT_LT(shifted_rms, 0.5 * unshifted);
}

}  // namespace
}  // namespace has
