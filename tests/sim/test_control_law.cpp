// sim/control_law.h, the one control law of run_closed_loop and the studio's live
// simulation: the index each mode reads, the MPC re-plan's horizon and warm start.
// The plan's entries are all distinct, so an index off by one or a shift applied
// twice picks a different number and fails.
#include <gtest/gtest.h>

#include "sim/control_law.h"

namespace has {
namespace {

// N steps; control j is (0.01 j, 0.5 - 0.002 j, -0.3 + 0.004 j), inside the paper's box;
// gains and states distinct per step too.
Trajectory distinct_plan(int N) {
  Trajectory plan;
  for (int j = 0; j < N; ++j) {
    plan.controls.push_back(Control(0.01 * j, 0.5 - 0.002 * j, -0.3 + 0.004 * j));
    FeedbackGain L = FeedbackGain::Zero();
    L(kMotor, kTheta) = -0.1 - 0.001 * j;
    L(kValve1, kOmega) = 0.02 + 0.0003 * j;
    plan.gains.push_back(L);
  }
  for (int j = 0; j <= N; ++j) plan.states.push_back(State(-0.7 + 0.004 * j, 0.01 * j, 0.0, 0.0, 0.0));
  return plan;
}

const ControlBounds kBox;  // the paper's: vv in [0, 1], vm in [-1, 1]

TEST(ControlLaw, OpenLoopPlaysTheControlsThenHoldsTheLast) {
  const Trajectory plan = distinct_plan(20);
  const State x(0.3, 0.2, 0.1, 0.1, 0.0);  // far from the plan: open loop ignores it
  EXPECT_EQ(plan_control(RunMode::kOpenLoop, plan, 7, x, kBox), plan.controls[7]);
  EXPECT_EQ(plan_control(RunMode::kOpenLoop, plan, 25, x, kBox), plan.controls[19]);
}

TEST(ControlLaw, FeedbackIsThePolicyThenTheLastGainAroundTheFinalState) {
  const Trajectory plan = distinct_plan(20);
  const State x(-0.62, 0.05, 0.0, 0.0, 0.0);
  EXPECT_EQ(plan_control(RunMode::kFeedback, plan, 7, x, kBox), policy_control(plan, 7, x, kBox));
  const Control past = plan.controls[19] + plan.gains[19] * (x - plan.states[20]);
  EXPECT_EQ(plan_control(RunMode::kFeedback, plan, 23, x, kBox), past.cwiseMax(kBox.lower).cwiseMin(kBox.upper));
  EXPECT_NE(plan_control(RunMode::kFeedback, plan, 23, x, kBox), plan.controls[19]) << "the gain did nothing";
}

// A plan made `since` steps ago is read at `since`, not at the run's step; once stale
// beyond its horizon, at its last step.
TEST(ControlLaw, MpcReadsTheNewestPlanAtTheStepsSinceItWasMade) {
  const Trajectory plan = distinct_plan(20);
  const State x(-0.6, 0.03, 0.0, 0.0, 0.0);
  EXPECT_EQ(mpc_control(plan, 3, x, kBox), policy_control(plan, 3, x, kBox));
  EXPECT_EQ(mpc_control(plan, 31, x, kBox), policy_control(plan, 19, x, kBox));
}

TEST(ControlLaw, MpcReplanShrinksToTheDeadlineThenRecedes) {
  OptimalControlProblem task;
  task.horizon = 150;
  const Trajectory active = distinct_plan(110);  // made at step 40 of the task
  const State x(-0.2, 0.4, 0.1, 0.2, 0.05);
  // At step 43, three steps after the active plan was made: 107 steps to the deadline.
  const MpcReplan early = mpc_replan(task, active, 43, 3, x, 50);
  EXPECT_EQ(early.problem.horizon, 107);
  EXPECT_EQ(early.problem.x0, x);
  ASSERT_EQ(early.warm_start.size(), 107u);
  for (int j = 0; j < 107; ++j) EXPECT_EQ(early.warm_start[j], active.controls[j + 3]) << j;
  // At step 140 only 10 steps remain: the minimum, 50 steps, receding. Shifted by 80
  // the plan has 30 entries left; its last control fills the other 20.
  const MpcReplan late = mpc_replan(task, active, 140, 80, x, 50);
  EXPECT_EQ(late.problem.horizon, 50);
  for (int j = 0; j < 50; ++j) EXPECT_EQ(late.warm_start[j], active.controls[std::min(j + 80, 109)]) << j;
  EXPECT_EQ(late.warm_start[49], active.controls[109]);
  // A task shorter than the minimum keeps its own horizon.
  task.horizon = 30;
  EXPECT_EQ(mpc_replan(task, active, 29, 1, x, 50).problem.horizon, 30);
}

// A tracking task's re-plan at step j follows the reference from step j on: its knot i
// is the task's knot j + i (the last sample held past the task's end), not knot i
// again. Every sample differs, so a reference left unshifted, shifted by the warm
// start's shift instead of the step, or off by one fails at the first knot.
TEST(ControlLaw, MpcReplanAtStepJUsesTheReferenceShiftedByJ) {
  OptimalControlProblem task;
  task.horizon = 150;
  task.cost.Wx_run = State(200.0, 0.5, 0.0, 0.0, 0.0);
  for (int k = 0; k <= task.horizon; ++k)
    task.cost.x_ref.push_back(State(-0.4 + 0.003 * k, 0.3 - 0.002 * k, 0.001 * k, 0.0, 0.0));
  task.cost.x_des = task.cost.x_ref.back();
  const Trajectory active = distinct_plan(150);
  const State x(-0.2, 0.4, 0.1, 0.2, 0.05);
  for (int j : {0, 1, 7, 99, 100, 140, 150, 163}) {
    const MpcReplan next = mpc_replan(task, active, j, 3, x, 50);
    for (int i = 0; i <= next.problem.horizon; ++i)
      ASSERT_EQ(next.problem.cost.reference(i), task.cost.reference(j + i)) << "step " << j << ", knot " << i;
    EXPECT_EQ(next.problem.cost.x_des, task.cost.x_des) << "the terminal target is the task's";
  }
  // A point-to-point task has no samples to shift: every knot's reference is x_des.
  OptimalControlProblem reach;
  reach.cost.x_des = State(0.1, 0.0, 0.0, 0.0, 0.0);
  const MpcReplan next = mpc_replan(reach, active, 40, 1, x, 50);
  EXPECT_TRUE(next.problem.cost.x_ref.empty());
  EXPECT_EQ(next.problem.cost.reference(5), reach.cost.x_des);
}

// The re-plan's solver continues the last one's mu (above the base's start), except
// after kNoDescent, which left mu past mu_max; every other option is the base's.
TEST(ControlLaw, MpcReplanOptionsCarryTheLastRegularisation) {
  IlqgOptions base;
  base.mu_initial = 3e-6;
  base.max_iterations = 7;
  base.cost_tolerance = 2e-6;
  const IlqgOptions carried = mpc_replan_options(base, 4.5e-3, IlqgTermination::kMaxIterations);
  EXPECT_EQ(carried.mu_initial, 4.5e-3);
  EXPECT_EQ(carried.max_iterations, 7);
  EXPECT_EQ(carried.cost_tolerance, 2e-6);
  EXPECT_EQ(mpc_replan_options(base, 4.5e-3, IlqgTermination::kCostConverged).mu_initial, 4.5e-3);
  // A solve that lowered mu below the start (or to 0) starts the next from the base's.
  EXPECT_EQ(mpc_replan_options(base, 1e-7, IlqgTermination::kCostConverged).mu_initial, 3e-6);
  EXPECT_EQ(mpc_replan_options(base, 0.0, IlqgTermination::kGradientConverged).mu_initial, 3e-6);
  EXPECT_EQ(mpc_replan_options(base, 2e10, IlqgTermination::kNoDescent).mu_initial, 3e-6);
}

}  // namespace
}  // namespace has
