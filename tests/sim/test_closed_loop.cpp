// Running plans on the MuJoCo plant: the three run modes, disturbances, mismatch.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ankle/analytic_dynamics.h"
#include "ankle/best_optimum.h"
#include "model/ankle_model.h"
#include "sim/closed_loop.h"

namespace has {
namespace {

OptimalControlProblem case_one_problem() {
  OptimalControlProblem p;
  p.x0 = State(-0.7, 0.0, 0.0, 0.0, 0.0);
  p.cost.Wx = State(100, 20, 0, 0, 0);
  p.cost.Wu = Control(0.1, 0.1, 1e-4);
  return p;
}

AnalyticDynamics case_one_planner(const mjModel* m) {
  return AnalyticDynamics(read_plant_parameters(m), DiscreteScheme::kMujocoEuler, 0.01);
}

// The whole default search, made once per process: the ClosedLoop suite runs in one
// (tests/sim/CMakeLists.txt), and every CaseOne starts from this plan.
const Trajectory& case_one_plan() {
  static const Trajectory plan = [] {
    const ModelPtr model = load_ankle_model(default_model_path());
    return plan_best(case_one_planner(model.get()), case_one_problem(), SlackLaw::kHard, 0.01).best.plan;
  }();
  return plan;
}

// The paper's Case 1 with the hybrid, planned on the MuJoCo scheme so that the
// undisturbed simulation replays the plan exactly.
struct CaseOne {
  ModelPtr model = load_ankle_model(default_model_path());
  AnalyticDynamics planner = case_one_planner(model.get());
  OptimalControlProblem problem = case_one_problem();
  Trajectory plan = case_one_plan();

  ClosedLoopResult run(RunMode mode, const Disturbance& disturbance, double duration = 1.5) {
    ClosedLoopSettings settings;
    settings.mode = mode;
    settings.duration_s = duration;
    settings.disturbance = disturbance;
    return run_closed_loop(model.get(), problem, plan, planner, settings);
  }
};

// A push of 5 N m for 50 ms at t = 0.5 s: 0.25 N m s, a quarter of a rad/s.
const Disturbance kPush{Disturbance::Kind::kImpulse, 0.5, 5.0, 0.05};

TEST(Disturbance, ImpulseAndStepAreOnWhenTheySayTheyAre) {
  EXPECT_EQ(kPush.torque_at(0.49), 0.0);
  EXPECT_EQ(kPush.torque_at(0.50), 5.0);
  EXPECT_EQ(kPush.torque_at(0.54), 5.0);
  EXPECT_EQ(kPush.torque_at(0.55), 0.0);  // 5 steps of 10 ms: 0.50 .. 0.54
  const Disturbance step{Disturbance::Kind::kStep, 1.0, -2.0, 0.0};
  EXPECT_EQ(step.torque_at(0.99), 0.0);
  EXPECT_EQ(step.torque_at(3.0), -2.0);
}

TEST(ClosedLoop, UndisturbedOpenLoopReplaysThePlan) {
  CaseOne c;
  const ClosedLoopResult r = c.run(RunMode::kOpenLoop, {});
  ASSERT_EQ(r.steps.size(), 150u);
  for (int k = 0; k < 150; ++k) {
    EXPECT_LT((r.steps[k].x - c.plan.states[k]).cwiseAbs().maxCoeff(), 1e-9) << k;
    EXPECT_EQ(r.steps[k].u, c.plan.controls[k]);
  }
  EXPECT_LT((r.final_state - c.plan.states.back()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ClosedLoop, FeedbackAndMpcRecoverFromAPushThatLeavesOpenLoopFarOff) {
  CaseOne c;
  const State open = c.run(RunMode::kOpenLoop, kPush).final_state;
  const State feedback = c.run(RunMode::kFeedback, kPush).final_state;
  const ClosedLoopResult mpc = c.run(RunMode::kMpc, kPush);
  EXPECT_GT(std::abs(open[kTheta]), 0.1);  // measured 0.152 rad
  EXPECT_LT(std::abs(feedback[kTheta]), 0.01);
  EXPECT_LT(std::abs(feedback[kOmega]), 0.05);
  EXPECT_LT(std::abs(mpc.final_state[kTheta]), 0.01);
  EXPECT_LT(std::abs(mpc.final_state[kOmega]), 0.1);
  EXPECT_EQ(mpc.replans, 150);
}

// The re-plan observer sees every re-plan as solved: once per re-plan, each with the
// options the carried mu gave it (the last one's result through mpc_replan_options),
// and a result whose plan spans the re-plan's own horizon. Catches an observer that is
// skipped, called before the solve, or handed the base options.
TEST(ClosedLoop, TheReplanObserverSeesEachReplanAsSolved) {
  CaseOne c;
  ClosedLoopSettings settings;
  settings.mode = RunMode::kMpc;
  settings.disturbance = kPush;
  struct Seen {
    int horizon, planned_knots;
    double mu_initial, mu;
    IlqgTermination termination;
  };
  std::vector<Seen> seen;
  settings.on_replan = [&](const MpcReplan& r, const IlqgOptions& o, const IlqgResult& result) {
    seen.push_back({r.problem.horizon, static_cast<int>(result.plan.controls.size()), o.mu_initial, result.mu,
                    result.termination});
  };
  const ClosedLoopResult mpc = run_closed_loop(c.model.get(), c.problem, c.plan, c.planner, settings);
  ASSERT_EQ(static_cast<int>(seen.size()), mpc.replans);
  ASSERT_GT(mpc.replans, 1);
  EXPECT_EQ(seen[0].mu_initial, settings.mpc_ilqg.mu_initial);
  int carried = 0;  // re-plans that started above the base mu
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].planned_knots, seen[i].horizon) << i;
    if (i == 0) continue;
    const IlqgOptions expected = mpc_replan_options(settings.mpc_ilqg, seen[i - 1].mu, seen[i - 1].termination);
    EXPECT_EQ(seen[i].mu_initial, expected.mu_initial) << i;
    carried += seen[i].mu_initial > settings.mpc_ilqg.mu_initial;
  }
  EXPECT_GT(carried, 0);  // the push's re-plans raise mu: the check above is not vacuous
}

// Re-planning every step, each re-plan's first control is applied at its own x0, so
// its gains are not formed (IlqgOptions::final_gains): the observer sees zero gains.
// Re-planning every second step, the loop follows the plan one step past its x0 and
// needs them: they are the full solve's. Catches the skip applied to every MPC run,
// or to none.
TEST(ClosedLoop, MpcFormsGainsOnlyWhenItFollowsAPlanBetweenReplans) {
  CaseOne c;
  for (const int every : {1, 2}) {
    ClosedLoopSettings settings;
    settings.mode = RunMode::kMpc;
    settings.disturbance = kPush;
    settings.replan_every = every;
    int replans = 0, with_gains = 0, matching = 0;
    settings.on_replan = [&](const MpcReplan& r, const IlqgOptions& o, const IlqgResult& result) {
      ++replans;
      bool any = false;
      for (const FeedbackGain& gain : result.plan.gains) any = any || !gain.isZero(0.0);
      with_gains += any;
      IlqgOptions full = o;
      full.final_gains = true;
      full.pool = nullptr;
      const IlqgResult again = solve_ilqg(c.planner, r.problem, r.warm_start, full);
      matching += again.cost == result.cost && again.plan.gains == result.plan.gains;
    };
    run_closed_loop(c.model.get(), c.problem, c.plan, c.planner, settings);
    ASSERT_GT(replans, 10) << every;
    EXPECT_EQ(with_gains, every == 1 ? 0 : replans) << every;
    EXPECT_EQ(matching, every == 1 ? 0 : replans) << every;
  }
}

TEST(ClosedLoop, MpcHoldsTheTargetAfterTheDeadline) {
  CaseOne c;
  const State open = c.run(RunMode::kOpenLoop, kPush, 4.0).final_state;
  const State mpc = c.run(RunMode::kMpc, kPush, 4.0).final_state;
  EXPECT_GT(std::abs(open[kTheta]) + std::abs(open[kOmega]), 0.1);  // still swinging
  EXPECT_LT(std::abs(mpc[kTheta]), 1e-3);
  EXPECT_LT(std::abs(mpc[kOmega]), 1e-3);
}

TEST(ClosedLoop, MismatchedPlantDiffersAndFeedbackCompensates) {
  CaseOne c;
  PlantParameters off = read_plant_parameters(c.model.get());
  // Case 1's hybrid plan drives the motor (the valves stay nearly shut), so the
  // mismatch must reach the motor for the open loop to miss: a weaker pneumatic side
  // alone left it at 3e-9 of terminal cost, and the old check (<=) passed with a
  // feedback that did nothing.
  off.alpha *= 0.8;
  off.Lp *= 1.2;
  off.ki *= 0.8;
  off.Lm *= 1.2;
  ClosedLoopSettings settings;
  settings.plant = off;
  settings.mode = RunMode::kOpenLoop;
  const State open = run_closed_loop(c.model.get(), c.problem, c.plan, c.planner, settings).final_state;
  settings.mode = RunMode::kFeedback;
  const State closed = run_closed_loop(c.model.get(), c.problem, c.plan, c.planner, settings).final_state;
  const auto error = [](const State& x) { return 100 * x[kTheta] * x[kTheta] + 20 * x[kOmega] * x[kOmega]; };
  // The mismatch must matter, or there is nothing to compensate: the undisturbed
  // open loop replays the plan to 1e-9 on the matched plant (UndisturbedOpenLoop...),
  // so a terminal cost above 1e-3 is the mismatch's doing.
  EXPECT_GT(error(open), 1e-3);
  // Feedback must do better, strictly: with a policy that ignores the state (L = 0)
  // the feedback run is the open-loop run, bit for bit, and this fails.
  EXPECT_LT(error(closed), error(open));
  // The caller's model is never changed by the simulation.
  EXPECT_DOUBLE_EQ(read_plant_parameters(c.model.get()).alpha, 100.0);
}

// Past the horizon the feedback mode keeps the last gain around the final planned
// state. The controls reach theta and omega only a step later, so that gain sees only
// the activations (P1, P2, i); with the paper's Wx (theta and omega only) it is zero,
// and so is its current column on Table I's motor, whose Euler step is dead-beat
// (dt Rm / Lm = 1: the next current does not depend on this one). Here Lm = 0.013 and
// a terminal weight on the activations make the gain non-zero, and a simulated motor
// with twice the counter-EMF term vc moves the current off the final planned one, so
// the law must act after the horizon. (Found on the way: past the horizon this law
// never corrects the angle, whatever the weights.)
TEST(ClosedLoop, FeedbackPastTheHorizonAppliesTheLastGain) {
  CaseOne c;
  PlantParameters p = read_plant_parameters(c.model.get());
  p.Lm = 0.013;
  write_plant_parameters(p, c.model.get());
  AnalyticDynamics planner(p, DiscreteScheme::kMujocoEuler, 0.01);
  c.problem.cost.Wx = State(100, 20, 3, 3, 0.5);
  const Trajectory plan = plan_best(planner, c.problem, SlackLaw::kHard, 0.01).best.plan;
  const int N = plan.horizon(), last = N - 1;
  ASSERT_GT(plan.gains[last].col(kCurrent).cwiseAbs().maxCoeff(), 1e-3) << "no gain on the current";
  ClosedLoopSettings settings;
  settings.mode = RunMode::kFeedback;
  settings.duration_s = 2.2;
  PlantParameters off = p;
  off.vc *= 2.0;
  settings.plant = off;
  const ClosedLoopResult r = run_closed_loop(c.model.get(), c.problem, plan, planner, settings);
  ASSERT_EQ(r.steps.size(), 220u);
  const ControlBounds box = c.problem.effective_bounds();
  int acted = 0;
  for (int k = N; k < 220; ++k) {
    const State& x = r.steps[k].x;
    const Control expected = (plan.controls[last] + plan.gains[last] * (x - plan.states.back()))
                                 .cwiseMax(box.lower).cwiseMin(box.upper);
    EXPECT_LT((r.steps[k].u - expected).cwiseAbs().maxCoeff(), 1e-15) << "step " << k;
    acted += (r.steps[k].u - plan.controls[last]).cwiseAbs().maxCoeff() > 1e-6;
  }
  EXPECT_GT(acted, 0) << "the law never moved the control off the last planned one";
}

TEST(ClosedLoop, MaskedControlsStayZeroInEveryMode) {
  CaseOne c;
  c.problem.actuators = ActuatorSet::kMotorOnly;
  c.plan = plan_best(c.planner, c.problem, SlackLaw::kHard, 0.01).best.plan;
  for (RunMode mode : {RunMode::kOpenLoop, RunMode::kFeedback, RunMode::kMpc}) {
    for (const ExecutedStep& s : c.run(mode, kPush).steps) {
      EXPECT_EQ(s.u[kValve1], 0.0);
      EXPECT_EQ(s.u[kValve2], 0.0);
    }
  }
}

}  // namespace
}  // namespace has
