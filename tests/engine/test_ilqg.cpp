// The ILQG solver's contract on the paper's problem (engine/ilqg.h), for both cases,
// all three actuator sets and both slack laws: the cost never increases, the
// controls stay in the box, masked controls and their feedback rows are exactly
// zero, the returned trajectory is the rollout of its controls, the smooth problem
// converges, and a set cancel flag stops the solve at once.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <tuple>

#include "ankle/ilqg.h"
#include "paper_problem.h"

namespace has {
namespace {

using test::kCase1;
using test::kCase2;

struct Solved {
  OptimalControlProblem problem;
  IlqgResult result;
};

Solved solve(const State& x0, ActuatorSet set, SlackLaw law, double width) {
  Solved s{test::paper_problem(x0, set), {}};
  AnalyticDynamics dynamics = test::analytic_dynamics(law, width);
  s.result = solve_ilqg(dynamics, s.problem, test::zero_controls());
  return s;
}

using Params = std::tuple<State, ActuatorSet, SlackLaw>;

class IlqgContract : public ::testing::TestWithParam<Params> {
 protected:
  void SetUp() override {
    const auto& [x0, set, law] = GetParam();
    solved_ = solve(x0, set, law, 0.02);
  }
  Solved solved_;
};

TEST_P(IlqgContract, CostNeverIncreasesAndMatchesTheFinalTrajectory) {
  const IlqgResult& r = solved_.result;
  ASSERT_GE(r.cost_history.size(), 2u) << "the solver made no progress from zero controls";
  EXPECT_GE(r.iterations, static_cast<int>(r.cost_history.size()) - 1)
      << "at most one history entry per iteration";
  for (size_t k = 1; k < r.cost_history.size(); ++k) {
    EXPECT_LE(r.cost_history[k], r.cost_history[k - 1]) << "iteration " << k;
  }
  EXPECT_EQ(r.cost, r.cost_history.back());
  EXPECT_LT(r.cost, r.cost_history.front());
  const Trajectory& plan = r.plan;
  EXPECT_NEAR(r.cost, solved_.problem.cost.total(plan.states, plan.controls), 1e-12 * r.cost);
}

TEST_P(IlqgContract, TrajectoryIsTheRolloutOfItsControls) {
  const auto& [x0, set, law] = GetParam();
  const Trajectory& plan = solved_.result.plan;
  ASSERT_EQ(plan.horizon(), test::kHorizon);
  ASSERT_EQ(plan.states.size(), static_cast<size_t>(test::kHorizon + 1));
  ASSERT_EQ(plan.gains.size(), static_cast<size_t>(test::kHorizon));
  EXPECT_EQ(plan.states.front(), x0);
  AnalyticDynamics dynamics = test::analytic_dynamics(law, 0.02);
  const std::vector<State> replay = rollout(dynamics, x0, plan.controls);
  ASSERT_EQ(replay.size(), plan.states.size());
  double worst = 0.0;
  for (size_t k = 0; k < replay.size(); ++k) {
    worst = std::max(worst, (replay[k] - plan.states[k]).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, 1e-12);
}

TEST_P(IlqgContract, ControlsStayInTheBoxAndMaskedOnesAreExactlyZero) {
  const auto& [x0, set, law] = GetParam();
  const ControlBounds box = solved_.problem.bounds;
  const Trajectory& plan = solved_.result.plan;
  for (int k = 0; k < plan.horizon(); ++k) {
    const Control& u = plan.controls[k];
    for (int j = 0; j < kControlDim; ++j) {
      EXPECT_GE(u[j], box.lower[j]) << "step " << k << " control " << j;
      EXPECT_LE(u[j], box.upper[j]) << "step " << k << " control " << j;
      if (control_enabled(set, j)) continue;
      EXPECT_EQ(u[j], 0.0) << "masked control " << j << " at step " << k;
      EXPECT_EQ(plan.gains[k].row(j).cwiseAbs().maxCoeff(), 0.0)
          << "feedback row of masked control " << j << " at step " << k;
    }
    EXPECT_TRUE(plan.gains[k].allFinite()) << "step " << k;
  }
  // The enabled controls are used: the plan is not trivially zero.
  double enabled_usage = 0.0;
  for (const Control& u : plan.controls)
    for (int j = 0; j < kControlDim; ++j)
      if (control_enabled(set, j)) enabled_usage += std::abs(u[j]);
  EXPECT_GT(enabled_usage, 1.0);
}

std::string param_name(const ::testing::TestParamInfo<Params>& info) {
  const SlackLaw law = std::get<2>(info.param);
  return test::case_name(std::get<0>(info.param)) + "_" +
         std::string(to_string(std::get<1>(info.param))) +
         (law == SlackLaw::kHard ? "_hard" : "_smooth");
}

INSTANTIATE_TEST_SUITE_P(PaperProblem, IlqgContract,
                         ::testing::Combine(::testing::Values(kCase1, kCase2),
                                            ::testing::ValuesIn(test::kAllSets),
                                            ::testing::Values(SlackLaw::kHard, SlackLaw::kSmooth)),
                         param_name);

TEST(Ilqg, SmoothPaperProblemTerminatesConverged) {
  for (const State& x0 : {kCase1, kCase2}) {
    for (ActuatorSet set : test::kAllSets) {
      for (double width : {0.01, 0.05}) {
        const Solved s = solve(x0, set, SlackLaw::kSmooth, width);
        EXPECT_TRUE(is_converged(s.result.termination))
            << test::label(x0, set) << " width " << width << ": " << to_string(s.result.termination);
        EXPECT_NE(s.result.termination, IlqgTermination::kMaxIterations);
      }
    }
  }
}

TEST(Ilqg, InitialControlsAreProjectedIntoTheEffectiveBox) {
  // A start far outside the box (and using masked controls) is a valid start: the
  // solver projects it first, so the initial cost is that of the projected controls.
  const OptimalControlProblem problem = test::paper_problem(kCase1, ActuatorSet::kMotorOnly);
  AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kSmooth, 0.02);
  IlqgOptions options;
  options.max_iterations = 0;
  const std::vector<Control> wild(test::kHorizon, Control(5.0, -3.0, 7.0));
  const IlqgResult r = solve_ilqg(dynamics, problem, wild, options);
  for (const Control& u : r.plan.controls) EXPECT_EQ(u, Control(0.0, 0.0, 1.0));
  const std::vector<Control> projected(test::kHorizon, Control(0.0, 0.0, 1.0));
  const std::vector<State> states = rollout(dynamics, problem.x0, projected);
  ASSERT_EQ(r.cost_history.size(), 1u);
  EXPECT_DOUBLE_EQ(r.cost_history.front(), problem.cost.total(states, projected));
}

TEST(Ilqg, AlreadySetCancelFlagStopsBeforeAnyIteration) {
  const std::atomic<bool> cancel{true};
  for (ActuatorSet set : test::kAllSets) {
    const OptimalControlProblem problem = test::paper_problem(kCase2, set);
    AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kHard, 0.01);
    IlqgOptions options;
    options.cancel = &cancel;
    const IlqgResult r = solve_ilqg(dynamics, problem, test::zero_controls(), options);
    EXPECT_EQ(r.termination, IlqgTermination::kCancelled) << to_string(set);
    EXPECT_LE(r.iterations, 1) << to_string(set);
    EXPECT_LE(r.cost_history.size(), 2u) << to_string(set);
    EXPECT_FALSE(is_converged(r.termination));
    // What it returns is still a consistent trajectory (here: the initial rollout).
    ASSERT_EQ(r.plan.states.size(), static_cast<size_t>(test::kHorizon + 1));
    EXPECT_EQ(r.cost, problem.cost.total(r.plan.states, r.plan.controls));
  }
}

TEST(Ilqg, UnsetCancelFlagChangesNothing) {
  const std::atomic<bool> cancel{false};
  const OptimalControlProblem problem = test::paper_problem(kCase1, ActuatorSet::kHybrid);
  AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kSmooth, 0.02);
  IlqgOptions options;
  options.cancel = &cancel;
  const IlqgResult with_flag = solve_ilqg(dynamics, problem, test::zero_controls(), options);
  const IlqgResult without = solve_ilqg(dynamics, problem, test::zero_controls());
  EXPECT_EQ(with_flag.cost, without.cost);
  EXPECT_EQ(with_flag.iterations, without.iterations);
  EXPECT_TRUE(is_converged(with_flag.termination));
}

// A zero weight on an enabled control is allowed (Wu >= 0) and makes the problem no
// harder. It currently breaks the solver: once mu decays to exactly 0, Q_uu of that
// control at k = N-1 is 0 (u reaches theta, omega only a step later and Vxx_N has no
// weight on P, i) and so is Q_u; solve_box_qp returns kConverged on its zero gradient
// before any positive-definiteness check, backward_pass factorises the singular block
// unchecked, the gains become NaN, and the NaN feedforward is reused as the next box
// QP's warm start, so every later pass fails until mu_max: kNoDescent, which
// is_converged() accepts, at cost 8.66 (with Wu_vm = 1e-4 the same solve reaches 3.6e-5).
// This failed until engine/ilqg.cpp checked that factorisation (and discarded a non-finite
// feedforward).
TEST(Ilqg, ZeroWeightOnAnEnabledControlIsSolved) {
  for (const Control& Wu : {Control(0.1, 0.1, 0.0), Control(0.0, 0.0, 1e-4)}) {
    for (ActuatorSet set : test::kAllSets) {
      bool zero_on_enabled = false;
      for (int j = 0; j < kControlDim; ++j) zero_on_enabled |= control_enabled(set, j) && Wu[j] == 0.0;
      if (!zero_on_enabled) continue;  // the weight of a masked control is irrelevant
      const OptimalControlProblem problem = test::paper_problem(kCase1, set, Wu);
      AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kSmooth, 0.02);
      const IlqgResult r = solve_ilqg(dynamics, problem, test::zero_controls());
      for (const FeedbackGain& L : r.plan.gains) ASSERT_TRUE(L.allFinite()) << to_string(set);
      // With a small positive weight instead, every set reaches about 1e-7 here; the
      // singular direction may slow the solve down (a local fix of the NaN alone leaves
      // the hybrid at 1.4e-3 after 300 iterations), but it must get somewhere.
      EXPECT_LT(r.cost, 1e-2)
          << to_string(set) << " Wu " << Wu.transpose() << ": " << to_string(r.termination);
    }
  }
}

TEST(Ilqg, DivergentStartIsReportedNotSolved) {
  // A time step so large the explicit Euler rollout of the fast motor current blows up.
  PlantParameters p = test::nominal_parameters();
  AnalyticDynamics dynamics(p, DiscreteScheme::kExplicitEuler, 10.0);
  OptimalControlProblem problem = test::paper_problem(kCase2, ActuatorSet::kHybrid);
  problem.horizon = 400;
  const IlqgResult r = solve_ilqg(dynamics, problem, std::vector<Control>(400, Control(1.0, 0.0, 1.0)));
  EXPECT_EQ(r.termination, IlqgTermination::kNonFiniteStart);
  EXPECT_EQ(r.iterations, 0);
}

TEST(Ilqg, RolloutReturnsHorizonPlusOneStatesFromX0) {
  AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  const std::vector<Control> controls(7, Control(0.2, 0.1, -0.3));
  const std::vector<State> states = rollout(dynamics, kCase2, controls);
  ASSERT_EQ(states.size(), 8u);
  EXPECT_EQ(states[0], kCase2);
  State x = kCase2;
  for (int k = 0; k < 7; ++k) {
    x = dynamics.step(x, controls[k]);
    EXPECT_EQ(states[k + 1], x);
  }
}

}  // namespace
}  // namespace has
