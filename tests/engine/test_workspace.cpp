// The solver's workspace (engine/ilqg.h, IlqgWorkspace), kept across MPC re-plans: a
// solve with a workspace that an earlier solve of another problem (another horizon,
// start, actuator set) has filled gives exactly, bit for bit, what a solve without one
// gives. Only the allocations are spared; a workspace whose stale feedforward terms
// leaked into the box QP's warm starts, or whose stale gains survived a pass, changes
// the iterates and fails here.
#include <gtest/gtest.h>

#include "ankle/ilqg.h"
#include "paper_problem.h"

namespace has {
namespace {

void expect_identical(const IlqgResult& a, const IlqgResult& b) {
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.termination, b.termination);
  EXPECT_EQ(a.cost_history, b.cost_history);
  ASSERT_EQ(a.plan.states.size(), b.plan.states.size());
  ASSERT_EQ(a.plan.gains.size(), b.plan.gains.size());
  for (std::size_t k = 0; k < a.plan.controls.size(); ++k) {
    EXPECT_EQ(a.plan.controls[k], b.plan.controls[k]) << k;
    EXPECT_EQ(a.plan.gains[k], b.plan.gains[k]) << k;
    EXPECT_EQ(a.plan.states[k + 1], b.plan.states[k + 1]) << k;
  }
}

TEST(IlqgWorkspace, AReusedWorkspaceGivesTheSolveWithoutOneBitForBit) {
  AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  IlqgWorkspace workspace;
  // Fill it with a longer Case 2 pneumatic solve first: every vector longer than the
  // next problem's and full of another problem's numbers.
  OptimalControlProblem other = test::paper_problem(test::kCase2, ActuatorSet::kPneumaticOnly);
  other.horizon = 180;
  solve_ilqg(dynamics, other, test::zero_controls(other.horizon), {}, &workspace);
  ASSERT_EQ(workspace.A.size(), 180u);

  const OptimalControlProblem problem = test::paper_problem(test::kCase1, ActuatorSet::kHybrid);
  IlqgOptions options;
  options.max_iterations = 40;  // mid-solve: the iterates, not only a converged end, must agree
  const IlqgResult fresh = solve_ilqg(dynamics, problem, test::zero_controls(), options);
  const IlqgResult reused = solve_ilqg(dynamics, problem, test::zero_controls(), options, &workspace);
  expect_identical(reused, fresh);
  // And again from the plan just made (an MPC re-plan's warm start), with the
  // workspace as that solve left it.
  const IlqgResult warm_fresh = solve_ilqg(dynamics, problem, fresh.plan.controls, options);
  const IlqgResult warm_reused = solve_ilqg(dynamics, problem, fresh.plan.controls, options, &workspace);
  expect_identical(warm_reused, warm_fresh);
}

}  // namespace
}  // namespace has
