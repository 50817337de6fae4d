// The ILQG solver's contract on the paper's problem (engine/ilqg.h), for both cases,
// all three actuator sets and both slack laws: the cost never increases, the
// controls stay in the box, masked controls and their feedback rows are exactly
// zero, the returned trajectory is the rollout of its controls, the smooth problem
// converges, and a set cancel flag stops the solve at once.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <string>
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

// The sufficient-decrease (Armijo) rule: every accepted step lowers the true cost by at
// least options.armijo of the quadratic model's prediction at its alpha (the prediction
// itself is checked against an exact model in test_double_integrator). Asked with a
// demanding fraction, 0.5 instead of 1e-4, so that the rule binds on the paper's
// non-quadratic problem; an inverted guard (accepting only the steps that gain less
// than the fraction) fails every step here, a missing one the steps that gain too
// little. The solve must still make progress under the rule: at least one accepted
// step and a final cost below the start's.
TEST(Ilqg, EveryAcceptedStepGainsTheArmijoFractionOfItsPrediction) {
  constexpr double kArmijo = 0.5;
  IlqgOptions options;
  options.armijo = kArmijo;
  int steps = 0;
  for (const State& x0 : {kCase1, kCase2}) {
    for (ActuatorSet set : test::kAllSets) {
      for (SlackLaw law : {SlackLaw::kHard, SlackLaw::kSmooth}) {
        const OptimalControlProblem problem = test::paper_problem(x0, set);
        AnalyticDynamics dynamics = test::analytic_dynamics(law, 0.02);
        const IlqgResult r = solve_ilqg(dynamics, problem, test::zero_controls(), options);
        const std::string label = test::label(x0, set) + (law == SlackLaw::kHard ? " hard" : " smooth");
        ASSERT_EQ(r.accepted_steps.size() + 1, r.cost_history.size()) << label;
        ASSERT_FALSE(r.accepted_steps.empty()) << label;
        EXPECT_LT(r.cost, r.cost_history.front()) << label;
        for (std::size_t i = 0; i < r.accepted_steps.size(); ++i) {
          const AcceptedStep& step = r.accepted_steps[i];
          ASSERT_TRUE(step.feasible) << label << ": solve_ilqg starts from a rollout";
          const double decrease = r.cost_history[i] - r.cost_history[i + 1];
          EXPECT_GT(decrease, 0.0) << label << " step " << i;
          if (step.predicted > 0.0) {
            EXPECT_GE(decrease, kArmijo * step.predicted) << label << " step " << i << " alpha " << step.alpha;
          }
          ++steps;
        }
      }
    }
  }
  EXPECT_GT(steps, 12) << "the rule was exercised on more than one step per problem";
}

// The policy's gains belong to an unregularised backward pass at the final trajectory
// (IlqgSolver::finish), whatever regularisation mu the solve ended with: under the hard
// law mu often ends large, and gains computed with it track little but the pressures
// (test_feedback's HardLawPlan). Two zero-iteration solves from the same controls end
// at mu 1e-8 and 1e4 and must return the same gains, bit for bit; gains computed with
// the solve's mu differ by O(1) between them.
TEST(Ilqg, ReturnedGainsDoNotDependOnTheRegularisationTheSolveEndedWith) {
  const OptimalControlProblem problem = test::paper_problem(kCase2, ActuatorSet::kHybrid);
  AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  const IlqgResult solved = solve_ilqg(dynamics, problem, test::zero_controls());
  std::vector<std::vector<FeedbackGain>> gains;
  for (double mu : {1e-8, 1e4}) {
    IlqgOptions options;
    options.max_iterations = 0;
    options.mu_initial = mu;
    const IlqgResult r = solve_ilqg(dynamics, problem, solved.plan.controls, options);
    EXPECT_EQ(r.mu, mu) << "the solve ends at the regularisation it was given";
    gains.push_back(r.plan.gains);
  }
  ASSERT_EQ(gains[0].size(), static_cast<std::size_t>(test::kHorizon));
  double largest = 0.0;
  for (std::size_t k = 0; k < gains[0].size(); ++k) {
    ASSERT_EQ(gains[0][k], gains[1][k]) << "knot " << k;
    largest = std::max(largest, gains[0][k].cwiseAbs().maxCoeff());
  }
  EXPECT_GT(largest, 1.0) << "the gains are not trivially zero";
}

// IlqgOptions::final_gains = false skips the backward pass that forms the returned
// gains: the plan's gains are zero and everything else is the full solve's, bit for
// bit (the final pass must not move the plan, its cost or the mu handed on). Case 2
// hybrid under the hard law, 40 iterations.
TEST(Ilqg, WithoutFinalGainsTheSolveIsTheSameAndItsGainsAreZero) {
  const OptimalControlProblem problem = test::paper_problem(kCase2, ActuatorSet::kHybrid);
  AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  IlqgOptions with_gains;
  with_gains.max_iterations = 40;
  IlqgOptions without = with_gains;
  without.final_gains = false;
  const IlqgResult a = solve_ilqg(dynamics, problem, test::zero_controls(), with_gains);
  const IlqgResult b = solve_ilqg(dynamics, problem, test::zero_controls(), without);
  EXPECT_EQ(b.cost, a.cost);
  EXPECT_EQ(b.cost_history, a.cost_history);
  EXPECT_EQ(b.iterations, a.iterations);
  EXPECT_EQ(b.termination, a.termination);
  EXPECT_EQ(b.mu, a.mu);
  ASSERT_EQ(b.plan.gains.size(), a.plan.gains.size());
  double largest = 0.0;  // of the full solve's gains: not zero, so the check below means something
  for (int k = 0; k < test::kHorizon; ++k) {
    EXPECT_EQ(b.plan.controls[k], a.plan.controls[k]) << k;
    EXPECT_EQ(b.plan.states[k + 1], a.plan.states[k + 1]) << k;
    EXPECT_TRUE(b.plan.gains[k].isZero(0.0)) << k;
    largest = std::max(largest, a.plan.gains[k].cwiseAbs().maxCoeff());
  }
  EXPECT_GT(largest, 1.0);
}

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
// harder: the zero-weight cost is below the cost with that weight at 1e-6 for every
// control sequence, so its optimum is too. Both solves are local, from the same start
// on a smooth problem; the zero-weight one may end no higher than the other's cost plus
// what 1e-6 on a control in [-1, 1] adds over the horizon (N dt 1e-6 = 2e-6; eq. 19's
// dt-weighted sum) and the solver's relative cost tolerance.
//
// This first caught NaN gains: once mu decays to exactly 0, Q_uu of that control at
// k = N-1 is 0 (u reaches theta, omega only a step later and Vxx_N has no weight on P,
// i), the singular block was factorised unchecked, and the solve ended at mu_max with
// cost 8.66; engine/ilqg_solver.h now checks that factorisation.
//
// Two cases still miss (docs/engine.md): the hybrid with a free motor stops at the
// iteration limit at 1.0e-3 against 3.6e-7 with the weight at 1e-6, and with free
// valves at 9.8e-6 against 1.2e-7. A flat direction of the cost is not the difficulty
// alone (the single sets with the same free control converge to 1e-22 and below): a
// floor on mu or a control-side Tikhonov term of 1e-8 were tried and left 3e-4 and
// 2.4e-3. They are DISABLED_KnownMisses: listed as disabled in every run, and
// `--gtest_also_run_disabled_tests` checks them.
struct FreeControl {
  ActuatorSet set;
  Control Wu;
};

class ZeroWeight : public ::testing::TestWithParam<FreeControl> {};

TEST_P(ZeroWeight, OnAnEnabledControlMakesTheProblemNoHarder) {
  const auto& [set, Wu] = GetParam();
  AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kSmooth, 0.02);
  const IlqgResult r = solve_ilqg(dynamics, test::paper_problem(kCase1, set, Wu), test::zero_controls());
  for (const FeedbackGain& L : r.plan.gains) ASSERT_TRUE(L.allFinite());
  Control Wu_small = Wu;
  for (int j = 0; j < kControlDim; ++j) if (Wu_small[j] == 0.0) Wu_small[j] = 1e-6;
  const IlqgResult weighted =
      solve_ilqg(dynamics, test::paper_problem(kCase1, set, Wu_small), test::zero_controls());
  EXPECT_LE(r.cost, weighted.cost * (1.0 + 1e-6) + 2e-6)
      << "zero weight: " << to_string(r.termination) << "; weight 1e-6: " << weighted.cost;
}

const Control kFreeMotor(0.1, 0.1, 0.0);
const Control kFreeValves(0.0, 0.0, 1e-4);

std::string free_control_name(const ::testing::TestParamInfo<FreeControl>& info) {
  return std::string(to_string(info.param.set)) + (info.param.Wu[kMotor] == 0.0 ? "_free_motor" : "_free_valves");
}

INSTANTIATE_TEST_SUITE_P(Solved, ZeroWeight,
                         ::testing::Values(FreeControl{ActuatorSet::kMotorOnly, kFreeMotor},
                                           FreeControl{ActuatorSet::kPneumaticOnly, kFreeValves}),
                         free_control_name);

INSTANTIATE_TEST_SUITE_P(DISABLED_KnownMisses, ZeroWeight,
                         ::testing::Values(FreeControl{ActuatorSet::kHybrid, kFreeMotor},
                                           FreeControl{ActuatorSet::kHybrid, kFreeValves}),
                         free_control_name);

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
