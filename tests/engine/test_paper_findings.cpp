// The findings of Matsubara et al. 2011 (Sec. IV-B, Fig. 3, Fig. 4, Table III) as
// they come out of our model: default Wu = (0.1, 0.1, 1e-4) on (vv1, vv2, vm), the
// hard slack flag, explicit Euler (eq. 11), plans by plan_best.
//
// "Reaches the target" means |theta_N| < 0.01 rad and |omega_N| < 0.02 rad/s; the
// hybrid's plans end within about 2e-4 of it, so these tolerances are loose.
//
// Where our model and the paper part ways, the tests pin down what our model does:
//  - the paper reports that the motor alone fails in both cases; in our model it
//    reaches the target in Case 1 (cost about 3.6e-5: gravity's torque at -0.7 rad,
//    1.6 N m, is within the motor's 2 N m) and fails only in Case 2;
//  - the paper reports the pneumatic alone as imprecise; in our model it reaches the
//    target in both cases once the search escapes the poor local optima that a single
//    ILQG run from zero controls stalls in. The paper's imprecise pneumatic is, in our
//    reading, a stalled solve, not a limit of the actuator. (Changed: the first version
//    of this search stalled in Case 2 too, 0.03 rad short, and these tests said so.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "ankle/best_optimum.h"
#include "paper_problem.h"

namespace has {
namespace {

using test::kCase1;
using test::kCase2;

constexpr double kThetaTolerance = 0.01;
constexpr double kOmegaTolerance = 0.02;

const PlanResult& planned(const State& x0, ActuatorSet set, bool escape = true) {
  static std::map<std::tuple<bool, int, bool>, PlanResult> cache;
  const auto key = std::make_tuple(x0 == kCase1, static_cast<int>(set), escape);
  auto it = cache.find(key);
  if (it == cache.end()) {
    const AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kHard, 0.01);
    EscapeOptions options;
    options.enabled = escape;
    it = cache.emplace(key, plan_best(dynamics, test::paper_problem(x0, set), SlackLaw::kHard, 0.01, options)).first;
    const Trajectory& plan = it->second.best.plan;
    std::printf("%-16s %-6s cost %.4e  theta_N %+.3e  omega_N %+.3e  Ua %.2f  Um %.2f\n",
                test::label(x0, set).c_str(), escape ? "escape" : "single", it->second.best.cost,
                plan.states.back()[kTheta], plan.states.back()[kOmega],
                test::pneumatic_usage(plan.controls), test::motor_usage(plan.controls));
  }
  return it->second;
}

bool reaches_target(const Trajectory& plan) {
  const State& x = plan.states.back();
  return std::abs(x[kTheta]) < kThetaTolerance && std::abs(x[kOmega]) < kOmegaTolerance;
}

TEST(PaperFindings, HybridReachesTheTargetInBothCases) {
  for (const State& x0 : {kCase1, kCase2}) {
    const State& x = planned(x0, ActuatorSet::kHybrid).best.plan.states.back();
    EXPECT_LT(std::abs(x[kTheta]), kThetaTolerance) << test::case_name(x0);
    EXPECT_LT(std::abs(x[kOmega]), kOmegaTolerance) << test::case_name(x0);
  }
}

TEST(PaperFindings, HybridCostIsNoHigherThanEitherSingleActuator) {
  for (const State& x0 : {kCase1, kCase2}) {
    const double hybrid = planned(x0, ActuatorSet::kHybrid).best.cost;
    for (ActuatorSet single : {ActuatorSet::kMotorOnly, ActuatorSet::kPneumaticOnly}) {
      EXPECT_LE(hybrid, planned(x0, single).best.cost * (1.0 + 1e-9))
          << test::case_name(x0) << " vs " << to_string(single);
    }
  }
  // In Case 2, where the motor alone fails, the hybrid is far cheaper than both.
  const double hybrid2 = planned(kCase2, ActuatorSet::kHybrid).best.cost;
  EXPECT_LT(hybrid2, 0.1 * planned(kCase2, ActuatorSet::kMotorOnly).best.cost);
  EXPECT_LT(hybrid2, 0.1 * planned(kCase2, ActuatorSet::kPneumaticOnly).best.cost);
}

TEST(PaperFindings, Case2UsesMorePneumaticThanCase1) {
  // Table III: Ua = 32.3 (Case 1) and 64.8 (Case 2). Ours are much smaller (the cheap
  // motor does most of the work under this Wu), but the ordering holds, and Case 2
  // uses the valves at all while Case 1 leaves them shut.
  const double ua1 = test::pneumatic_usage(planned(kCase1, ActuatorSet::kHybrid).best.plan.controls);
  const double ua2 = test::pneumatic_usage(planned(kCase2, ActuatorSet::kHybrid).best.plan.controls);
  EXPECT_GT(ua2, ua1);
  EXPECT_GT(ua2, 0.0);
}

TEST(PaperFindings, MotorAloneReachesCase1ButNotCase2) {
  // The paper reports the motor failing in BOTH cases. In our model it reaches the
  // target in Case 1 and fails in Case 2 only, ending near theta = 0.17 rad.
  const PlanResult& case1 = planned(kCase1, ActuatorSet::kMotorOnly);
  EXPECT_TRUE(reaches_target(case1.best.plan));
  const PlanResult& case2 = planned(kCase2, ActuatorSet::kMotorOnly);
  EXPECT_FALSE(reaches_target(case2.best.plan));
  // That miss is not a solver artefact: the motor is at its limit, its voltage at a
  // bound for most of the horizon (more than half the steps).
  int saturated = 0;
  for (const Control& u : case2.best.plan.controls) saturated += std::abs(u[kMotor]) >= 1.0 - 1e-9;
  EXPECT_GT(2 * saturated, test::kHorizon);
}

TEST(PaperFindings, PneumaticAloneReachesTheTargetInBothCasesOnceTheSolverEscapesItsPoorOptima) {
  // The paper reports the pneumatic alone as imprecise. With one ILQG solve from zero
  // controls we reproduce that in Case 1: it stalls short of the target. With the
  // search (plan_best) the same actuator reaches it in both cases: the imprecision was a
  // poor local optimum of the solver, not of the pneumatic.
  const PlanResult& stalled = planned(kCase1, ActuatorSet::kPneumaticOnly, false);
  EXPECT_FALSE(reaches_target(stalled.best.plan));
  for (const State& x0 : {kCase1, kCase2}) {
    EXPECT_TRUE(reaches_target(planned(x0, ActuatorSet::kPneumaticOnly).best.plan)) << test::case_name(x0);
  }
}

TEST(PaperFindings, InCase2ThePneumaticAloneDoesAnOrderOfMagnitudeBetterThanTheMotorAlone) {
  // Strong but slow against weak but fast: the pneumatic reaches what the motor cannot
  // (the hybrid's lead over both is HybridCostIsNoHigherThanEitherSingleActuator's).
  const double motor = planned(kCase2, ActuatorSet::kMotorOnly).best.cost;
  const double pneumatic = planned(kCase2, ActuatorSet::kPneumaticOnly).best.cost;
  EXPECT_LT(10.0 * pneumatic, motor);
}

}  // namespace
}  // namespace has
