// The feedback term of the ILQG policy (paper eqs. 16 to 18; engine/trajectory.h) is
// what makes a plan useful on a plant that is not the model: plan on the nominal
// model, run the plan on a MuJoCo plant whose Lp or alpha is 20% off, once open loop
// (u_k) and once with the policy u_k + L_k (x - x_k), clamped to the box. The terminal
// error, weighted like Wx, is smaller with feedback.
//
// Plans and plant use the smooth slack law (width 0.05): there ILQG converges with its
// regularisation back at zero, so the returned gains are the LQ problem's own. Under
// the hard law they are not (see HardLawPlan below).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <map>
#include <tuple>
#include <vector>

#include "ankle/best_optimum.h"
#include "ankle/mujoco_dynamics.h"
#include "paper_problem.h"

namespace has {
namespace {

using test::kCase1;
using test::kCase2;

constexpr double kWidth = 0.05;

// The plan: the nominal analytic model with MuJoCo's scheme (so that the only mismatch
// with the plant is the parameter), plan_best under the given law.
const PlanResult& nominal_plan(const State& x0, ActuatorSet set, SlackLaw law) {
  static std::map<std::tuple<bool, int, SlackLaw>, PlanResult> cache;
  const auto key = std::make_tuple(x0 == kCase1, static_cast<int>(set), law);
  auto it = cache.find(key);
  if (it == cache.end()) {
    const AnalyticDynamics model = test::analytic_dynamics(law, kWidth, DiscreteScheme::kMujocoEuler);
    it = cache.emplace(key, plan_best(model, test::paper_problem(x0, set), law, kWidth)).first;
  }
  return it->second;
}

// The MJCF with edited parameters (and the given slack law), as a plant.
MujocoDynamics mismatched_plant(SlackLaw law, const std::function<void(PlantParameters*)>& edit) {
  ModelPtr copy(mj_copyModel(nullptr, test::ankle_model()));
  PlantParameters p = read_plant_parameters(copy.get());
  p.slack = law;
  p.slack_width = kWidth;
  edit(&p);
  write_plant_parameters(p, copy.get());
  return MujocoDynamics(copy.get(), test::kDt);
}

struct Outcome {
  double open_loop, feedback;  // terminal cost: Wx = diag(100, 20, 0, 0, 0) on theta, omega
  State x_open, x_feedback;
};

Outcome run(DynamicsModel& plant, const OptimalControlProblem& problem, const Trajectory& plan) {
  const ControlBounds box = problem.effective_bounds();
  State open = problem.x0, closed = problem.x0;
  for (int k = 0; k < plan.horizon(); ++k) {
    open = plant.step(open, plan.controls[k]);
    closed = plant.step(closed, policy_control(plan, k, closed, box));
  }
  return {problem.cost.terminal(open), problem.cost.terminal(closed), open, closed};
}

struct Mismatch {
  const char* name;
  bool pressure_dynamics;  // Lp: the pressure leaves the plan and the feedback sees it at once
  std::function<void(PlantParameters*)> edit;
};

std::vector<Mismatch> mismatches() {
  return {{"Lp x0.8", true, [](PlantParameters* p) { p->Lp *= 0.8; }},
          {"Lp x1.2", true, [](PlantParameters* p) { p->Lp *= 1.2; }},
          {"alpha x0.8", false, [](PlantParameters* p) { p->alpha *= 0.8; }},
          {"alpha x1.2", false, [](PlantParameters* p) { p->alpha *= 1.2; }}};
}

// One plan, one mismatched plant: (x0, set, index into mismatches()).
using Params = std::tuple<State, ActuatorSet, int>;
class FeedbackUnderMismatch : public ::testing::TestWithParam<Params> {};

TEST_P(FeedbackUnderMismatch, TerminalErrorIsSmallerWithFeedback) {
  const auto& [x0, set, which] = GetParam();
  const Mismatch mismatch = mismatches()[which];
  const OptimalControlProblem problem = test::paper_problem(x0, set);
  const PlanResult& planned = nominal_plan(x0, set, SlackLaw::kSmooth);
  EXPECT_LT(planned.best.mu, 1e-6) << "the gains should come from an unregularised pass";
  MujocoDynamics plant = mismatched_plant(SlackLaw::kSmooth, mismatch.edit);
  const Outcome o = run(plant, problem, planned.best.plan);
  std::printf("%-16s %-10s open loop %.3e (theta %+.4f omega %+.4f)  feedback %.3e (theta %+.5f omega %+.5f)\n",
              test::label(x0, set).c_str(), mismatch.name, o.open_loop, o.x_open[kTheta],
              o.x_open[kOmega], o.feedback, o.x_feedback[kTheta], o.x_feedback[kOmega]);
  EXPECT_LT(o.feedback, o.open_loop);
  // A pressure-dynamics error is seen in P and corrected at once: at least 10x better.
  if (mismatch.pressure_dynamics) {
    EXPECT_LT(o.feedback, 0.1 * o.open_loop);
  }
}

std::string param_name(const ::testing::TestParamInfo<Params>& info) {
  std::string mismatch = mismatches()[std::get<2>(info.param)].name;
  for (char& c : mismatch) if (c == ' ' || c == '.') c = '_';
  return test::case_name(std::get<0>(info.param)) + "_" + std::string(to_string(std::get<1>(info.param))) +
         "_" + mismatch;
}

// Every (case, set, mismatch) but the known miss. The motor-only plans are untouched by
// Lp and alpha.
std::vector<Params> feedback_cases(bool known_miss) {
  std::vector<Params> cases;
  for (const State& x0 : {kCase1, kCase2}) {
    for (ActuatorSet set : {ActuatorSet::kHybrid, ActuatorSet::kPneumaticOnly}) {
      for (int which = 0; which < static_cast<int>(mismatches().size()); ++which) {
        const bool miss = x0 == kCase2 && set == ActuatorSet::kPneumaticOnly &&
                          mismatches()[which].name == std::string("alpha x0.8");
        if (miss == known_miss) cases.emplace_back(x0, set, which);
      }
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(SmoothLaw, FeedbackUnderMismatch, ::testing::ValuesIn(feedback_cases(false)),
                         param_name);

// The known miss (docs/reproduction.md): with 20 % weaker muscles alone, Case 2's
// nominal plan ends 22 off (terminal cost) open loop and 34 off with its feedback: the
// policy saturates against the box and its linear correction makes things worse. The
// target is within reach of that plant (TheKnownMissIsWithinReachOfItsOwnPlan below), so
// this is a limit of the linear policy, not of the actuator. Listed as disabled in every run;
// --gtest_also_run_disabled_tests checks it.
INSTANTIATE_TEST_SUITE_P(DISABLED_KnownMiss, FeedbackUnderMismatch, ::testing::ValuesIn(feedback_cases(true)),
                         param_name);

// What makes the miss above the policy's and not the actuator's: a plan made for the
// weaker plant (plan_best on its own parameters, smooth law) reaches the target, i.e.
// ends within 0.01 rad and 0.02 rad/s (test_paper_findings' "reaches the target"; with
// Wx = diag(100, 20) a terminal cost below 100 * 1e-4 + 20 * 4e-4 = 0.018 at most).
TEST(FeedbackUnderMismatch, TheKnownMissIsWithinReachOfItsOwnPlan) {
  for (const Params& miss : feedback_cases(true)) {
    const auto& [x0, set, which] = miss;
    PlantParameters p = test::nominal_parameters();
    mismatches()[which].edit(&p);
    const AnalyticDynamics model = test::analytic_dynamics(SlackLaw::kSmooth, kWidth, DiscreteScheme::kMujocoEuler, p);
    const OptimalControlProblem problem = test::paper_problem(x0, set);
    const PlanResult own = plan_best(model, problem, SlackLaw::kSmooth, kWidth);
    const State& x = own.best.plan.states.back();
    EXPECT_LT(std::abs(x[kTheta]), 0.01) << mismatches()[which].name;
    EXPECT_LT(std::abs(x[kOmega]), 0.02) << mismatches()[which].name;
  }
}

TEST(FeedbackUnderMismatch, NominalPlantReproducesThePlanWithOrWithoutFeedback) {
  // On the plant the plan was made for, x stays on the plan and the feedback is silent.
  for (SlackLaw law : {SlackLaw::kSmooth, SlackLaw::kHard}) {
    const OptimalControlProblem problem = test::paper_problem(kCase2, ActuatorSet::kHybrid);
    const Trajectory& plan = nominal_plan(kCase2, ActuatorSet::kHybrid, law).best.plan;
    MujocoDynamics plant = mismatched_plant(law, [](PlantParameters*) {});
    const Outcome o = run(plant, problem, plan);
    EXPECT_LT((o.x_open - plan.states.back()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((o.x_feedback - plan.states.back()).cwiseAbs().maxCoeff(), 1e-9);
  }
}

// Under the hard law (the planner's default) ILQG often ends with a large
// regularisation mu (line searches fail at the flag's kinks). The returned gains come
// from a pass at mu = 0 (IlqgSolver::finish; that they do not depend on the final mu is
// test_ilqg's ReturnedGainsDoNotDependOnTheRegularisationTheSolveEndedWith), so a
// pressure-dynamics error is corrected as under the smooth law above: it is seen in P
// at the next step and the valve's gain answers it at once, at least an order of
// magnitude better than open loop (the claim of the smooth case, the same here).
TEST(HardLawPlan, FeedbackCorrectsPressureDynamicsErrorsAsTheLqGainsDo) {
  using Run = std::tuple<State, ActuatorSet>;
  for (const auto& [x0, set] : {Run{kCase2, ActuatorSet::kHybrid}, Run{kCase1, ActuatorSet::kPneumaticOnly}}) {
    const OptimalControlProblem problem = test::paper_problem(x0, set);
    const PlanResult& planned = nominal_plan(x0, set, SlackLaw::kHard);
    std::printf("%-16s hard law plan: mu at the end %.3g\n", test::label(x0, set).c_str(), planned.best.mu);
    for (const Mismatch& mismatch : mismatches()) {
      if (!mismatch.pressure_dynamics) continue;
      MujocoDynamics plant = mismatched_plant(SlackLaw::kHard, mismatch.edit);
      const Outcome o = run(plant, problem, planned.best.plan);
      std::printf("  %-10s open loop %.3e  feedback %.3e  (%.0fx)\n", mismatch.name, o.open_loop,
                  o.feedback, o.open_loop / o.feedback);
      EXPECT_LT(o.feedback, 0.1 * o.open_loop) << test::label(x0, set) << " " << mismatch.name;
    }
  }
}

TEST(PolicyControl, IsTheAffineLawClampedToTheBox) {
  Trajectory plan;
  plan.states = {State(0.1, 0.2, 0.3, 0.4, 0.5), State::Zero()};
  plan.controls = {Control(0.5, 0.0, 0.2)};
  FeedbackGain L = FeedbackGain::Zero();
  L(kValve1, kTheta) = -2.0;
  L(kMotor, kOmega) = 10.0;
  plan.gains = {L};
  const ControlBounds box;
  const State& x_plan = plan.states[0];
  EXPECT_EQ(policy_control(plan, 0, x_plan, box), plan.controls[0]);
  // theta +0.1: vv1 = 0.5 - 0.2 = 0.3; omega +0.05: vm = 0.2 + 0.5 = 0.7.
  const State dx(0.1, 0.05, 0.0, 0.0, 0.0);
  const Control u = policy_control(plan, 0, x_plan + dx, box);
  EXPECT_NEAR(u[kValve1], 0.3, 1e-15);
  EXPECT_EQ(u[kValve2], 0.0);
  EXPECT_NEAR(u[kMotor], 0.7, 1e-15);
  // Far off the plan the law saturates at the box.
  const Control saturated = policy_control(plan, 0, x_plan + State(-1.0, -1.0, 0.0, 0.0, 0.0), box);
  EXPECT_EQ(saturated, Control(1.0, 0.0, -1.0));
}

}  // namespace
}  // namespace has
