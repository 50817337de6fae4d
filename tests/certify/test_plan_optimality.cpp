// The default plan against the independent certificate on a fixed subset: the paper's
// six runs (Case 1 and 2, motor, pneumatic, hybrid) under both readings of the printed
// Wu (Table II settings, hard flag, explicit Euler). For each, the certificate
// (IPOPT, started from the plan and from its own starts) must find nothing cheaper than
// the plan by more than 0.1 %: issue 8's target for the default plan. Both costs are
// re-rolled on the certificate's model, so they are the same function.
//
// The best costs known from the issue (IPOPT with many starts and a polish) are printed
// beside, not asserted: the certificate's mode-schedule polish beats five of them.
//
// All twelve meet the target. Five of them (pneumatic and hybrid under the hard flag)
// missed it, 0.9 % to 7.3 % above the certificate's best, until plan_best gained its own
// mode-schedule polish (ankle/schedule_polish.h, docs/optimality.md); they were
// DISABLED_KnownMisses until then.
#include <gtest/gtest.h>

#include <cstdio>
#include <tuple>

#include "app/certify_problem.h"
#include "app/planning.h"
#include "scenario/random_scenario.h"
#include "scenario/scenario.h"

namespace has {
namespace {

constexpr double kTarget = 1e-3;  // issue 8: within 0.1 % of the best known

struct PaperRun {
  int which;
  ActuatorSet set;
  Control Wu;
  double best_known;  // issue 8's table
};

const PaperRun kMet[] = {
    {1, ActuatorSet::kMotorOnly, kDefaultWu, 3.6144e-5},
    {1, ActuatorSet::kHybrid, kDefaultWu, 3.6144e-5},
    {2, ActuatorSet::kMotorOnly, kDefaultWu, 3.6108},
    {1, ActuatorSet::kMotorOnly, kPaperWuAsPrinted, 0.036091},
    {2, ActuatorSet::kMotorOnly, kPaperWuAsPrinted, 3.7590},
    {2, ActuatorSet::kPneumaticOnly, kPaperWuAsPrinted, 0.0026975},
    {2, ActuatorSet::kHybrid, kPaperWuAsPrinted, 0.0026366},
    // Missed (by 0.9 % to 7.3 %) until the planner's own mode-schedule polish
    // (ankle/schedule_polish.h) became plan_best's last stage under the hard law.
    {1, ActuatorSet::kPneumaticOnly, kDefaultWu, 0.0098402},
    {2, ActuatorSet::kPneumaticOnly, kDefaultWu, 0.026091},
    {2, ActuatorSet::kHybrid, kDefaultWu, 0.00064054},
    {1, ActuatorSet::kPneumaticOnly, kPaperWuAsPrinted, 0.0022668},
    {1, ActuatorSet::kHybrid, kPaperWuAsPrinted, 0.0022235},
};

class PlanOptimality : public ::testing::TestWithParam<PaperRun> {};

TEST_P(PlanOptimality, TheCertificateFindsNothingCheaperThanThePlanByMoreThanATenthOfAPercent) {
  const PaperRun& run = GetParam();
  Scenario s = paper_case(run.which);
  s.actuators = run.set;
  s.Wu = run.Wu;
  const ModelPtr m = load_scenario_model(s);
  // The default options, as `certify` and the random suite use them: their caps are CPU
  // time, so the machine's load does not decide what IPOPT reaches.
  const CertifyOutcome o = run_certify(s, m.get(), {}, CertifyOptions{});
  const double plan = o.certificate.ilqg_cost, certified = o.certificate.best_cost;
  std::printf("case %d %-9s Wu (%g, %g, %g): plan %.6g  certificate %.6g (%s)  plan/best known %.4f\n",
              run.which, std::string(to_string(run.set)).c_str(), run.Wu[0], run.Wu[1], run.Wu[2], plan,
              certified, o.certificate.best_start.c_str(), plan / run.best_known);
  ASSERT_TRUE(std::isfinite(plan) && std::isfinite(certified));
  EXPECT_LE(plan, (1.0 + kTarget) * certified) << "the certificate found a cheaper plan";
}

std::string run_name(const ::testing::TestParamInfo<PaperRun>& info) {
  const PaperRun& r = info.param;
  return "case" + std::to_string(r.which) + "_" + std::string(to_string(r.set)) +
         (r.Wu == kDefaultWu ? "_default_Wu" : "_printed_Wu");
}

INSTANTIATE_TEST_SUITE_P(PaperRuns, PlanOptimality, ::testing::ValuesIn(kMet), run_name);

// Two smooth-law scenarios of the random suite (pneumatic only, seed 2011) where every
// start's ILQG stopped 0.5 % above the certificate: on -022 at its iteration cap, on
// -118 by its cost test, after a step the line search had cut to alpha = 2^-10
// (docs/optimality.md). The smooth finish (EscapeOptions::smooth_finish_iterations)
// must close both. Catches a plan without the finish, and a finish whose cost test
// still stops on a short step.
std::string random_row_name(const ::testing::TestParamInfo<int>& info) {
  return "random_2011_" + std::to_string(info.param);
}

class SmoothFinish : public ::testing::TestWithParam<int> {};

TEST_P(SmoothFinish, BringsThePlanWithinATenthOfAPercentOfTheCertificate) {
  const Scenario s = random_scenario(2011, GetParam());
  ASSERT_EQ(s.slack, SlackLaw::kSmooth);
  const ModelPtr m = load_scenario_model(s);
  const CertifyOutcome o = run_certify(s, m.get(), {}, CertifyOptions{});
  const double plan = o.certificate.ilqg_cost, certified = o.certificate.best_cost;
  std::printf("%s: plan %.8g (%s)  certificate %.8g (%s)\n", s.name.c_str(), plan, o.plan.result.best_start.c_str(),
              certified, o.certificate.best_start.c_str());
  ASSERT_TRUE(std::isfinite(plan) && std::isfinite(certified));
  EXPECT_LE(plan, (1.0 + kTarget) * certified) << "the certificate found a cheaper plan";
  EXPECT_TRUE(o.plan.result.best_start.starts_with("finish of ")) << o.plan.result.best_start;
}

INSTANTIATE_TEST_SUITE_P(RandomSuite, SmoothFinish, ::testing::Values(22, 118), random_row_name);

// The certificate's start from the plan ("ilqg": IPOPT warm-started at the plan's
// controls and their rollout) must be a local check: from a feasible point it should
// end no dearer than that point, beyond the 0.1 % target. On three smooth-law rows of
// the suite it converges ("success") to a dearer point (docs/optimality.md,
// 2026-12-25): -132 by 0.17 %, -136 at 156 times the plan, -143 by 39 %, while its
// barrier followed IPOPT's adaptive schedule, large against these costs. Catches a
// start from the plan that does not hold its basin (SolveSettings::hold_guess); each
// row takes seconds.
class CertificateFromThePlan : public ::testing::TestWithParam<int> {};

TEST_P(CertificateFromThePlan, EndsNoDearerThanThePlan) {
  const Scenario s = random_scenario(2011, GetParam());
  ASSERT_EQ(s.slack, SlackLaw::kSmooth) << "the suite's generator changed";
  const ModelPtr m = load_scenario_model(s);
  const CertifyOutcome o = run_certify(s, m.get(), {}, CertifyOptions{});
  const CertifyStart* from_plan = nullptr;
  for (const CertifyStart& start : o.certificate.starts) if (start.label == "ilqg") from_plan = &start;
  ASSERT_NE(from_plan, nullptr) << "the certificate lists no start from the plan";
  std::printf("%s: plan %.8g  IPOPT from it %.8g (%s)\n", s.name.c_str(), o.certificate.ilqg_cost,
              from_plan->cost, from_plan->status.c_str());
  EXPECT_LE(from_plan->cost, (1.0 + kTarget) * o.certificate.ilqg_cost);
}

INSTANTIATE_TEST_SUITE_P(RandomSuite, CertificateFromThePlan, ::testing::Values(132, 136, 143), random_row_name);

bool is_hard_pneumatic(const Scenario& s) {
  return s.actuators == ActuatorSet::kPneumaticOnly && s.slack == SlackLaw::kHard;
}

// A search of the zero start and the carried straight line, without cross-set starts,
// and one polish: the plan of a test of one mechanism, in about a minute.
EscapeOptions zero_start_and_one_polish() {
  EscapeOptions options;
  options.co_contraction_levels = {};
  options.straight_line_start = false;
  options.random_starts = 0;
  options.cross_warm_starts = false;
  options.polished_starts = 1;
  options.polished_smooth_stages = 0;
  return options;
}

// random-2011-095 (pneumatic only, hard law, 441 knots): the carried straight line
// (EscapeOptions::carried_line_start) must keep its state guess through the whole
// continuation. Re-rolled from the controls alone, the straight line's smooth stages
// drifted out of IPOPT's basin (0.0033 at width 0.05, 0.0116 at 0.005) and every
// polish ended near 0.0104, 6.1 times the certificate's best, 0.0016960
// (`hybrid-studio certify` on the case, start "modes of random 3"; certifying live
// takes minutes). Only the zero start, the carried line and one polish: the plan takes
// about a minute (58 to 66 s at load 3 to 7, 20 s of CPU). Catches a continuation that drops the state guess after its
// first stage (with the guess dropped the plan ended at 0.010472, 6.2 times the
// certificate), and a stage cap too short for the first stage to leave the line's gaps.
// It is also sensitive to rounding: a box QP that tried the warm start's free set first
// (the same minimisers to 1e-8, other last bits; tried on 2026-12-25, not landed) left
// the stages to width 0.001 within 2 % but sent the 0.0005 stage to 3.83 and the
// hard-law solve to 57, so this failed with the guess still carried.
TEST(StateGuess, CarriedThroughTheContinuationReachesTheCertificatesBasinOnRandom095) {
  constexpr double kCertified = 0.0016960258546443098;
  const Scenario s = random_scenario(2011, 95);
  ASSERT_TRUE(is_hard_pneumatic(s)) << "the suite's generator changed";
  const ModelPtr m = load_scenario_model(s);
  const PlanOutcome plan = run_plan(s, m.get(), zero_start_and_one_polish());
  std::printf("%s: plan %.8g (%s), certificate %.8g\n", s.name.c_str(), plan.result.best.cost,
              plan.result.best_start.c_str(), kCertified);
  EXPECT_LE(plan.result.best.cost, (1.0 + kTarget) * kCertified);
  EXPECT_EQ(plan.result.best_start, "mode polish of carried straight line");
}

// random-2011-075 (pneumatic only, hard law, 212 knots): one string takes over from the
// other between knots 115 and 122. From the zero start the polish stopped at a
// schedule where each switch moved alone costs more (0.16778, 3.8 % above the best
// known); the handover moved as a whole, both switches one knot earlier, reaches the
// best known, 0.16156934 (the certificate's polish of an earlier plan,
// docs/bench/optimality/results.csv). Only the zero start and one polish, planned with
// and without the handover shifts (about 35 s of CPU for both), neither extended
// (EscapeOptions::extended_polish_solves: the polish's own moves are under test).
// Catches a polish without them: the plan without is checked to miss by more than 1 %.
TEST(HandoverShift, TakesThePolishToTheBestKnownOnRandom075) {
  constexpr double kBestKnown = 0.16156933644811936;
  const Scenario s = random_scenario(2011, 75);
  ASSERT_TRUE(is_hard_pneumatic(s)) << "the suite's generator changed";
  const ModelPtr m = load_scenario_model(s);
  EscapeOptions options = zero_start_and_one_polish();
  options.carried_line_start = false;
  options.extended_polish_solves = 0;
  const PlanOutcome with = run_plan(s, m.get(), options);
  options.mode_polish.handover_shifts = false;
  const PlanOutcome without = run_plan(s, m.get(), options);
  std::printf("%s: with handover shifts %.8g, without %.8g, best known %.8g\n", s.name.c_str(),
              with.result.best.cost, without.result.best.cost, kBestKnown);
  EXPECT_GT(without.result.best.cost, 1.01 * kBestKnown) << "the single moves reach it: the test shows nothing";
  EXPECT_LE(with.result.best.cost, (1.0 + kTarget) * kBestKnown);
  EXPECT_EQ(with.result.best_start, "mode polish of zero");
}

}  // namespace
}  // namespace has
