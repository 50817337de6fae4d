// plan_best (engine/best_optimum.h), the escape from the slack strings' poor local
// optima: never worse than the single ILQG solve from zero controls, much better
// where that solve stalls (pneumatic only, Case 1), the hybrid never worse than
// either single actuator set, and what it returns is a plan under the requested law.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <map>
#include <tuple>

#include "ankle/best_optimum.h"
#include "paper_problem.h"

namespace has {
namespace {

using test::kCase1;
using test::kCase2;

// Hard law (width irrelevant) or the smooth one at this width.
constexpr double kSmoothWidth = 0.01;

// plan_best is deterministic; each configuration is solved once per executable.
const PlanResult& planned(const State& x0, ActuatorSet set, SlackLaw law, bool escape,
                          const Control& Wu = test::kDefaultWu) {
  using Key = std::tuple<bool, int, SlackLaw, bool, double, double, double>;
  static std::map<Key, PlanResult> cache;
  const Key key{x0 == kCase1, static_cast<int>(set), law, escape, Wu[0], Wu[1], Wu[2]};
  auto it = cache.find(key);
  if (it == cache.end()) {
    const AnalyticDynamics dynamics = test::analytic_dynamics(law, kSmoothWidth);
    EscapeOptions options;
    options.enabled = escape;
    it = cache.emplace(key, plan_best(dynamics, test::paper_problem(x0, set, Wu), law, kSmoothWidth, options)).first;
  }
  return it->second;
}

std::string law_name(SlackLaw law) { return law == SlackLaw::kHard ? "hard" : "smooth"; }

using Params = std::tuple<State, ActuatorSet, SlackLaw>;
class PlanBest : public ::testing::TestWithParam<Params> {};

TEST_P(PlanBest, NeverWorseThanTheSingleZeroStart) {
  const auto& [x0, set, law] = GetParam();
  const PlanResult& single = planned(x0, set, law, false);
  const PlanResult& best = planned(x0, set, law, true);
  std::printf("%-16s %-6s single %.6e  best %.6e (start: %s)\n", test::label(x0, set).c_str(),
              law_name(law).c_str(), single.best.cost, best.best.cost, best.best_start.c_str());
  ASSERT_EQ(single.starts.size(), 1u);
  EXPECT_EQ(single.best_start, "zero");
  EXPECT_LE(best.best.cost, single.best.cost * (1.0 + 1e-12));
}

TEST_P(PlanBest, BestIsTheCheapestStartAndAPlanUnderTheRequestedLaw) {
  const auto& [x0, set, law] = GetParam();
  const PlanResult& best = planned(x0, set, law, true);
  ASSERT_FALSE(best.starts.empty());
  const auto cheapest = std::min_element(best.starts.begin(), best.starts.end(),
      [](const StartReport& a, const StartReport& b) { return a.cost < b.cost; });
  EXPECT_EQ(best.best.cost, cheapest->cost);
  const bool labelled = std::any_of(best.starts.begin(), best.starts.end(), [&](const StartReport& s) {
    return s.label == best.best_start && s.cost == best.best.cost;
  });
  EXPECT_TRUE(labelled) << best.best_start;
  // The zero start, the co-contraction start (valves enabled), two random starts, the
  // straight line, the carried straight line and the two siblings, in that order, and
  // for the hybrid the two single sets' whole plans; under the hard law then the mode polishes of the
  // cheapest distinct ones and of their smooth stages (ankle/schedule_polish.h, one
  // to max_polishes(EscapeOptions) of them), never under the smooth; under the smooth
  // law the one finish of the best listed start.
  const bool hard = law == SlackLaw::kHard;
  const bool hybrid = set == ActuatorSet::kHybrid;
  const std::size_t listed = (control_enabled(set, kValve1) ? 8u : 7u) + (hybrid ? 2u : 0u);
  EXPECT_EQ(best.starts.front().label, "zero");
  ASSERT_GE(best.starts.size(), listed);
  const std::size_t siblings = listed - (hybrid ? 3u : 1u);  // the second sibling
  EXPECT_EQ(best.starts[siblings - 3].label, "straight line");
  EXPECT_EQ(best.starts[siblings - 2].label, "carried straight line");
  EXPECT_EQ(best.starts[siblings].label.rfind("from ", 0), 0u) << best.starts[siblings].label;
  if (hybrid) {
    EXPECT_EQ(best.starts[listed - 2].label, "from the motor plan");
    EXPECT_EQ(best.starts[listed - 1].label, "from the pneumatic plan");
  }
  const std::size_t polishes = best.starts.size() - listed;
  if (hard) {
    EXPECT_GE(polishes, 1u);
    EXPECT_LE(polishes, static_cast<std::size_t>(max_polishes(EscapeOptions{})));
    for (std::size_t k = listed; k < best.starts.size(); ++k) {
      const std::string& label = best.starts[k].label;
      // The extension of the best polish, when its budget ended it, comes last.
      const bool extended = k + 1 == best.starts.size() && label.rfind("extended mode polish of ", 0) == 0;
      EXPECT_TRUE(extended || label.rfind("mode polish of ", 0) == 0) << label;
    }
  } else {
    ASSERT_EQ(polishes, 1u);
    const std::string& finish = best.starts[listed].label;
    ASSERT_EQ(finish.rfind("finish of ", 0), 0u) << finish;
    const std::string of = finish.substr(std::string("finish of ").size());
    EXPECT_TRUE(std::any_of(best.starts.begin(), best.starts.begin() + listed,
                            [&](const StartReport& r) { return r.label == of; })) << finish;
  }

  // Replayed through a fresh model with the requested law, the plan costs what it says
  // (so the continuation's smoothed stages do not leak into the result) ...
  const OptimalControlProblem problem = test::paper_problem(x0, set);
  AnalyticDynamics fresh = test::analytic_dynamics(law, kSmoothWidth);
  const Trajectory& plan = best.best.plan;
  const std::vector<State> replay = rollout(fresh, x0, plan.controls);
  EXPECT_NEAR(problem.cost.total(replay, plan.controls), best.best.cost, 1e-12 * best.best.cost);
  for (size_t k = 0; k < replay.size(); ++k) {
    ASSERT_LT((replay[k] - plan.states[k]).cwiseAbs().maxCoeff(), 1e-12) << "state " << k;
  }
  // ... and respects the actuator mask exactly.
  for (const Control& u : plan.controls) EXPECT_EQ(apply_mask(set, u), u);
}

std::string param_name(const ::testing::TestParamInfo<Params>& info) {
  return test::case_name(std::get<0>(info.param)) + "_" +
         std::string(to_string(std::get<1>(info.param))) + "_" + law_name(std::get<2>(info.param));
}

INSTANTIATE_TEST_SUITE_P(PaperProblem, PlanBest,
                         ::testing::Combine(::testing::Values(kCase1, kCase2),
                                            ::testing::ValuesIn(test::kAllSets),
                                            ::testing::Values(SlackLaw::kHard, SlackLaw::kSmooth)),
                         param_name);

TEST(PlanBest, EscapesTheStalledPneumaticOnlySolveInCase1) {
  // From zero controls ILQG stalls with muscle 1 doing the work while string 2 is
  // slack (cost about 4.3, theta_N about 0.18); the continuation finds a plan about
  // 400 times cheaper. Required here: at least 10 times.
  const PlanResult& single = planned(kCase1, ActuatorSet::kPneumaticOnly, SlackLaw::kHard, false);
  const PlanResult& best = planned(kCase1, ActuatorSet::kPneumaticOnly, SlackLaw::kHard, true);
  std::printf("pneumatic only, case 1, hard: single %.4f, escape %.5f, ratio %.0f\n",
              single.best.cost, best.best.cost, single.best.cost / best.best.cost);
  EXPECT_GT(single.best.cost, 1.0) << "the single start no longer stalls: revisit this test";
  EXPECT_LT(best.best.cost, 0.1 * single.best.cost);
}

// Each start reports its continuation's stages: the widths it was solved at, in order,
// each with that stage's cost and iterations. The zero start's first stage is checked
// against the same solve made here (ILQG from zero controls at width 0.05 with the
// stages' tolerance and cap): the same arithmetic, so the same bits. Under a smooth
// law of width 0.01 the chain stops above it (0.05, 0.02). Warm starts and polishes
// have no continuation. Catches stages reported in the wrong order, at the wrong
// width, with another stage's cost, or the final solve counted as a stage.
TEST(PlanBest, ReportsEachStartsContinuationStages) {
  const EscapeOptions defaults;
  for (SlackLaw law : {SlackLaw::kHard, SlackLaw::kSmooth}) {
    const PlanResult& best = planned(kCase1, ActuatorSet::kPneumaticOnly, law, true);
    const auto zero = std::find_if(best.starts.begin(), best.starts.end(), [](const StartReport& s) { return s.label == "zero"; });
    ASSERT_NE(zero, best.starts.end());
    std::vector<double> expected_widths;
    for (double w : defaults.continuation_widths) if (law == SlackLaw::kHard || w > kSmoothWidth) expected_widths.push_back(w);
    ASSERT_EQ(zero->stages.size(), expected_widths.size()) << law_name(law);
    int stage_iterations = 0;
    for (std::size_t j = 0; j < expected_widths.size(); ++j) {
      EXPECT_EQ(zero->stages[j].parameter, expected_widths[j]) << law_name(law) << " stage " << j;
      EXPECT_GT(zero->stages[j].iterations, 0);
      stage_iterations += zero->stages[j].iterations;
    }
    EXPECT_LT(stage_iterations, zero->iterations) << "the final solve is not a stage";
    AnalyticDynamics first = test::analytic_dynamics(SlackLaw::kSmooth, expected_widths[0]);
    IlqgOptions stage = defaults.ilqg;
    stage.cost_tolerance = defaults.stage_cost_tolerance;
    stage.max_iterations = defaults.stage_max_iterations;
    const IlqgResult r = solve_ilqg(first, test::paper_problem(kCase1, ActuatorSet::kPneumaticOnly),
                                    test::zero_controls(), stage);
    EXPECT_EQ(zero->stages[0].cost, r.cost) << law_name(law);
    EXPECT_EQ(zero->stages[0].iterations, r.iterations) << law_name(law);
    EXPECT_EQ(zero->stages[0].termination, r.termination) << law_name(law);
    for (const StartReport& s : best.starts) {
      if (s.label.starts_with("from ") || s.label.starts_with("mode polish of ") || s.label.starts_with("finish of ")) {
        EXPECT_TRUE(s.stages.empty()) << s.label;
      }
    }
  }
}

class HybridDominates : public ::testing::TestWithParam<std::tuple<State, Control>> {};

TEST_P(HybridDominates, HybridIsNeverWorseThanEitherSingleSet) {
  // The guarantee by construction: the hybrid's start from a single set's whole plan
  // (polish included) descends from that plan's cost. Started from the single set's
  // best start instead, the hybrid was 3.9 % above the pneumatic plan on
  // random-2011-023 of the optimality suite; the start's cost is checked to 1e-12,
  // the best to 1e-9 (solves that stop at a relative tolerance).
  const auto& [x0, Wu] = GetParam();
  const PlanResult& plan = planned(x0, ActuatorSet::kHybrid, SlackLaw::kHard, true, Wu);
  const double hybrid = plan.best.cost;
  for (ActuatorSet single : {ActuatorSet::kMotorOnly, ActuatorSet::kPneumaticOnly}) {
    const double other = planned(x0, single, SlackLaw::kHard, true, Wu).best.cost;
    const std::string label = "from the " + std::string(to_string(single)) + " plan";
    const auto start = std::find_if(plan.starts.begin(), plan.starts.end(),
                                    [&](const StartReport& s) { return s.label == label; });
    ASSERT_NE(start, plan.starts.end()) << label;
    EXPECT_LE(start->cost, other * (1.0 + 1e-12)) << test::case_name(x0) << " " << label;
    std::printf("%s Wu (%g, %g, %g): hybrid %.12e  %-9s %.12e  rel %.2e\n", test::case_name(x0).c_str(),
                Wu[0], Wu[1], Wu[2], hybrid, std::string(to_string(single)).c_str(), other,
                (hybrid - other) / other);
    EXPECT_LE(hybrid, other * (1.0 + 1e-9)) << test::case_name(x0) << " vs " << to_string(single);
  }
}

INSTANTIATE_TEST_SUITE_P(BothWeightOrders, HybridDominates,
                         ::testing::Combine(::testing::Values(kCase1, kCase2),
                                            ::testing::Values(test::kDefaultWu, test::kPrintedWu)));

TEST(PlanBest, AlreadySetCancelFlagIsReported) {
  // A cancelled plan_best is incomplete: it says so, and what it holds (possibly
  // nothing) is never presented as a converged plan.
  const std::atomic<bool> cancel{true};
  for (bool escape : {true, false}) {
    EscapeOptions options;
    options.enabled = escape;
    options.ilqg.cancel = &cancel;
    const AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kHard, 0.01);
    const PlanResult r = plan_best(dynamics, test::paper_problem(kCase2, ActuatorSet::kHybrid),
                                   SlackLaw::kHard, 0.01, options);
    EXPECT_TRUE(r.cancelled) << "escape " << escape;
    EXPECT_FALSE(is_converged(r.best.termination)) << "escape " << escape;
    EXPECT_LE(r.best.iterations, 1);
    for (const StartReport& s : r.starts) EXPECT_LE(s.iterations, 1) << s.label;
  }
}

// The anytime publication: every improvement is cheaper than the one before, each is a
// whole plan whose cost is that of its trajectory, and the last one is the result.
TEST(PlanBest, AnytimeImprovementsDecreaseAndEndWithTheResult) {
  const OptimalControlProblem problem = test::paper_problem(kCase2, ActuatorSet::kHybrid);
  const AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kHard, kSmoothWidth);
  std::vector<double> costs;
  std::vector<std::size_t> finished;
  PlanHooks hooks;
  hooks.on_improvement = [&](const PlanResult& so_far) {
    costs.push_back(so_far.best.cost);
    finished.push_back(so_far.starts.size());
    const Trajectory& plan = so_far.best.plan;
    ASSERT_EQ(plan.controls.size(), static_cast<size_t>(problem.horizon));
    EXPECT_NEAR(problem.cost.total(plan.states, plan.controls), so_far.best.cost, 1e-12 * so_far.best.cost);
  };
  const PlanResult r = plan_best(dynamics, problem, SlackLaw::kHard, kSmoothWidth, {}, hooks);
  ASSERT_FALSE(costs.empty());
  for (std::size_t k = 1; k < costs.size(); ++k) {
    EXPECT_LT(costs[k], costs[k - 1]) << "improvement " << k;
    EXPECT_GE(finished[k], finished[k - 1]);
  }
  EXPECT_EQ(costs.back(), r.best.cost);
  EXPECT_EQ(finished.front(), 1u) << "the first finished start is published at once";
}

// A budget far shorter than one start still returns a plan under the requested law,
// says that the budget ended it, and never reports it as converged.
TEST(PlanBest, AnExhaustedTimeBudgetReturnsTheBestPlanSoFar) {
  const OptimalControlProblem problem = test::paper_problem(kCase1, ActuatorSet::kPneumaticOnly);
  const AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kHard, kSmoothWidth);
  EscapeOptions options;
  options.budget_ms = 0.01;  // below one ILQG iteration of this 150-step problem
  const PlanResult r = plan_best(dynamics, problem, SlackLaw::kHard, kSmoothWidth, options);
  EXPECT_TRUE(r.budget_exhausted);
  EXPECT_FALSE(r.cancelled);
  ASSERT_FALSE(r.starts.empty());
  EXPECT_EQ(r.best.termination, IlqgTermination::kTimeBudget);
  EXPECT_FALSE(is_converged(r.best.termination));
  AnalyticDynamics fresh = test::analytic_dynamics(SlackLaw::kHard, kSmoothWidth);
  const std::vector<State> replay = rollout(fresh, problem.x0, r.best.plan.controls);
  EXPECT_NEAR(problem.cost.total(replay, r.best.plan.controls), r.best.cost, 1e-12 * r.best.cost);
}

}  // namespace
}  // namespace has
