// certify/mode_polish: the fixed-mode NLP is a hard-law trajectory of its schedule, and
// the polish is never worse than what it is given and finds the paper's best known
// Case 2 pneumatic-only cost from a poor plan.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "certify/certificate.h"
#include "certify/mode_polish.h"
#include "model/string_margins.h"
#include "paper_transcription.h"

namespace has {
namespace {

using test::paper_transcription;

double rerolled_cost(const TranscriptionProblem& problem, const std::vector<Control>& controls) {
  return transcription_cost(problem, roll_out(problem, problem.plant, controls), controls);
}

// Valves opened in turn (vv1 for the first third, vv2 after): both strings are taut
// and slack in parts of the rollout, so the schedule has runs of both modes.
std::vector<Control> alternating_valves(const TranscriptionProblem& problem) {
  std::vector<Control> controls(problem.horizon, Control::Zero());
  for (int k = 0; k < problem.horizon; ++k) {
    controls[k] = k < problem.horizon / 3 ? Control(0.8, 0.1, 0.0) : Control(0.05, 0.6, 0.0);
  }
  return controls;
}

// Case 2's pneumatic-only problem, where ILQG's first version stalled at 5 times the
// best known (issue 8): the hard flag is active on both strings.
TranscriptionProblem case2_pneumatic() {
  return paper_transcription(2, ActuatorSet::kPneumaticOnly);
}

TEST(ModeSchedule, IsTheHardFlagOfEachKnot) {
  const TranscriptionProblem problem = case2_pneumatic();
  const std::vector<State> states = roll_out(problem, problem.plant, alternating_valves(problem));
  const ModeSchedule modes = hard_mode_schedule(problem, states);
  ASSERT_EQ(static_cast<int>(modes.taut.size()), problem.horizon);
  int changes = 0;
  for (int k = 0; k < problem.horizon; ++k) {
    const JointTorques t = joint_torques(problem.plant, states[k]);
    EXPECT_EQ(modes.taut[k][0], t.h1 == 1.0) << "knot " << k;
    EXPECT_EQ(modes.taut[k][1], t.h2 == 1.0) << "knot " << k;
    if (k > 0 && modes.taut[k] != modes.taut[k - 1]) ++changes;
  }
  EXPECT_GE(changes, 2);  // the probe really has modes to hold
}

// Under a schedule every knot's state keeps its string margins on the schedule's side
// by kModeMargin (less IPOPT's bound relaxation, 1e-8, and its constraint tolerance,
// 1e-10), so the controls re-rolled under the hard law follow the NLP's states (the
// defects of 1e-10 grow through 150 steps of a joint that falls under gravity) and
// cost what IPOPT's objective says, to 1e-6 relative. A solve that ignored the schedule's
// flags or constraints, or a wrong margin Jacobian, breaks one of these.
TEST(ModeSchedule, ASolveUnderAScheduleIsAHardLawTrajectoryOfIt) {
  const TranscriptionProblem problem = case2_pneumatic();
  const std::vector<Control> controls = alternating_valves(problem);
  const std::vector<State> states = roll_out(problem, problem.plant, controls);
  const ModeSchedule modes = hard_mode_schedule(problem, states);
  const Multipliers none;
  const StageSolution solution = solve_transcription(
      problem, problem.plant, {states, controls}, {1e-10, 1e-10, 300, 20.0}, &none, &modes);
  ASSERT_TRUE(solution.success) << solution.status;
  for (int k = 1; k < problem.horizon; ++k) {
    const State& x = solution.point.states[k];
    const std::array<double, 2> margins = string_margins(problem.plant, x);
    for (int i = 0; i < 2; ++i) {
      if (modes.taut[k][i]) {
        EXPECT_GE(margins[i], kModeMargin - 1e-8 - 1e-10) << "knot " << k << " muscle " << i;
      } else {
        EXPECT_LE(margins[i], -kModeMargin + 1e-8 + 1e-10) << "knot " << k << " muscle " << i;
      }
    }
  }
  const double honest = rerolled_cost(problem, solution.point.controls);
  EXPECT_NEAR(honest, solution.objective, 1e-6 * solution.objective);
  EXPECT_LE(honest, rerolled_cost(problem, controls));  // a local solve from a feasible start
}

// A polish returns the cheapest of what it was given and what it found, each costed by
// re-rolling under the hard law.
TEST(ModePolish, IsNeverDearerThanTheGivenControls) {
  const TranscriptionProblem problem = case2_pneumatic();
  const std::vector<Control> controls = alternating_valves(problem);
  const ModePolishResult polished = polish_mode_schedule(problem, controls);
  EXPECT_EQ(polished.given_cost, rerolled_cost(problem, controls));
  EXPECT_LT(polished.cost, polished.given_cost);  // this start is far from any optimum
  EXPECT_EQ(polished.cost, rerolled_cost(problem, polished.controls));
  EXPECT_GE(polished.solves, 2);
  // Two solves cannot scan the neighbours of any schedule this start reaches: the
  // budget ended the polish, and it says so (the certificate then extends it).
  ModePolishOptions short_budget;
  short_budget.max_solves = 2;
  const ModePolishResult cut = polish_mode_schedule(problem, controls, short_budget);
  EXPECT_EQ(cut.solves, 2);
  EXPECT_TRUE(cut.exhausted);
}

// Best known cost of Case 2 pneumatic-only, default Wu order (issue 8's table, from
// IPOPT multi-starts and a polish outside this project). The certificate without the
// mode polish stopped at least 0.4 % above it (the plan, 1.005 times it, passed the
// 0.1 % check); with the polish it must reach it to the suite's 0.1 %.
TEST(ModePolish, TheCertificateReachesTheBestKnownCase2PneumaticCost) {
  const CertifyResult result = certify(case2_pneumatic(), nullptr);
  EXPECT_LE(result.best_cost, 0.026091 * 1.001) << "best start " << result.best_start;
  EXPECT_EQ(result.kkt_stage, "hard, modes fixed");
  EXPECT_LE(result.kkt.dual_infeasibility, 1e-6);
}

// With two solves per polish every "modes of" polish of Case 2 pneumatic is cut short
// by its budget, so the cheapest of them (its cost is the certificate's best without
// the extension: the polishes start from the cheapest starts and are never dearer)
// must be polished on as "extended modes of" it, to below that best. Catches an
// extension that never runs, or that is dropped when it is cheaper.
TEST(ModePolish, TheCertificateExtendsTheCheapestPolishItsBudgetCut) {
  CertifyOptions cut;
  cut.polish.max_solves = 2;
  cut.extended_polish_solves = 0;
  const CertifyResult without = certify(case2_pneumatic(), nullptr, cut);
  cut.extended_polish_solves = 24;
  const CertifyResult with = certify(case2_pneumatic(), nullptr, cut);
  ASSERT_FALSE(with.starts.empty());
  const CertifyStart& extended = with.starts.back();
  EXPECT_EQ(extended.label.rfind("extended modes of ", 0), 0u) << extended.label;
  EXPECT_LT(extended.cost, without.best_cost);
  EXPECT_EQ(with.best_cost, extended.cost);
  EXPECT_EQ(with.best_start, extended.label);
}

TEST(ModePolish, KeepsTheGivenControlsWhenNothingIsCheaper) {
  // The polish of its own result: nothing cheaper exists nearby, the cost is unchanged.
  const TranscriptionProblem problem = case2_pneumatic();
  const ModePolishResult first = polish_mode_schedule(problem, alternating_valves(problem));
  const ModePolishResult again = polish_mode_schedule(problem, first.controls);
  EXPECT_LE(again.cost, first.cost);
  EXPECT_GE(again.cost, first.cost * (1.0 - 1e-6));
  // It solved every neighbour and found none cheaper: not cut short by its budget.
  EXPECT_FALSE(again.exhausted) << again.solves << " solves";
  EXPECT_LT(again.solves, ModePolishOptions{}.max_solves);
}

TEST(ModePolish, RefusesASmoothProblem) {
  TranscriptionProblem problem = case2_pneumatic();
  problem.plant.slack = SlackLaw::kSmooth;
  EXPECT_THROW(polish_mode_schedule(problem, alternating_valves(problem)), std::invalid_argument);
}

}  // namespace
}  // namespace has
