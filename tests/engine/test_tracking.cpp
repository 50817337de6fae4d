// The running state cost of a tracking task (engine/quadratic_cost.h):
//   l_k = dt [u' Wu u + (x - r_k)' Wx_run (x - r_k)]
// its derivatives against centred finite differences, with distinct non-unit weights
// and a reference that differs per knot; and ILQG on the ankle following a sine with
// the running term against the same problem without it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "ankle/ilqg.h"
#include "paper_problem.h"

namespace has {
namespace {

QuadraticCost tracking_cost() {
  QuadraticCost c;
  c.dt = 0.02;
  c.x_des = State(0.3, -0.2, 0.1, 0.05, 0.4);
  c.Wx = State(70.0, 3.0, 0.2, 0.7, 1.9);
  c.Wu = Control(0.3, 0.07, 2.5);
  c.Wx_run = State(13.0, 0.6, 2.2, 0.45, 5.5);
  for (int k = 0; k <= 4; ++k) c.x_ref.push_back(State(0.1 * k - 0.3, 0.7 - 0.2 * k, 0.02 * k, 0.03, -0.1 * k));
  return c;
}

// Centred differences with h = 1e-6 are exact on a quadratic up to round-off: |l| ~ 1,
// so the error is ~ 1e-16 / 1e-6 = 1e-10. The Hessians are checked by differencing the
// analytic gradients (linear, so again exact up to ~1e-10). 1e-7 is far above that and
// far below what a wrong factor (2, dt, a swapped weight, the wrong knot's reference)
// changes: O(0.01) or more with these weights.
constexpr double kH = 1e-6;
constexpr double kTolerance = 1e-7;

TEST(TrackingCost, RunningDerivativesMatchFiniteDifferences) {
  const QuadraticCost cost = tracking_cost();
  const State x(0.9, -1.3, 0.25, 0.6, -0.8);
  const Control u(0.4, 0.15, -0.35);
  for (int k : {0, 2, 3}) {
    engine::KnotDerivatives<kStateDim, kControlDim> d;
    cost.running_derivatives(k, x, u, &d);
    ASSERT_TRUE(d.state_terms);
    for (int i = 0; i < kStateDim; ++i) {
      State e = State::Zero();
      e[i] = kH;
      EXPECT_NEAR(d.lx[i], (cost.running(k, x + e, u) - cost.running(k, x - e, u)) / (2 * kH), kTolerance);
      engine::KnotDerivatives<kStateDim, kControlDim> plus, minus;
      cost.running_derivatives(k, x + e, u, &plus);
      cost.running_derivatives(k, x - e, u, &minus);
      const State column = (plus.lx - minus.lx) / (2 * kH);
      for (int j = 0; j < kStateDim; ++j) EXPECT_NEAR(d.lxx(j, i), column[j], kTolerance) << k << " " << i << " " << j;
      // No cross term (the cost says so instead of writing zeros): lu does not move with x.
      EXPECT_FALSE(d.cross_terms);
      EXPECT_NEAR(((plus.lu - minus.lu) / (2 * kH)).cwiseAbs().maxCoeff(), 0.0, kTolerance);
    }
    for (int i = 0; i < kControlDim; ++i) {
      Control e = Control::Zero();
      e[i] = kH;
      EXPECT_NEAR(d.lu[i], (cost.running(k, x, u + e) - cost.running(k, x, u - e)) / (2 * kH), kTolerance);
      engine::KnotDerivatives<kStateDim, kControlDim> plus, minus;
      cost.running_derivatives(k, x, u + e, &plus);
      cost.running_derivatives(k, x, u - e, &minus);
      const Control column = (plus.lu - minus.lu) / (2 * kH);
      for (int j = 0; j < kControlDim; ++j) EXPECT_NEAR(d.luu(j, i), column[j], kTolerance);
    }
  }
  // The reference is per knot: the same state costs differently at knots 0 and 3.
  EXPECT_NE(cost.running(0, x, u), cost.running(3, x, u));
  // Past the reference's end its last state holds.
  EXPECT_EQ(cost.running(9, x, u), cost.running(4, x, u));
}

TEST(TrackingCost, TerminalDerivativesMatchFiniteDifferences) {
  const QuadraticCost cost = tracking_cost();
  const State x(0.9, -1.3, 0.25, 0.6, -0.8);
  engine::TerminalDerivatives<kStateDim, kControlDim> d;
  cost.terminal_derivatives(x, &d);
  for (int i = 0; i < kStateDim; ++i) {
    State e = State::Zero();
    e[i] = kH;
    EXPECT_NEAR(d.Vx[i], (cost.terminal(x + e) - cost.terminal(x - e)) / (2 * kH), 1e-6);
    engine::TerminalDerivatives<kStateDim, kControlDim> plus, minus;
    cost.terminal_derivatives(x + e, &plus);
    cost.terminal_derivatives(x - e, &minus);
    for (int j = 0; j < kStateDim; ++j) EXPECT_NEAR(d.Vxx(j, i), (plus.Vx[j] - minus.Vx[j]) / (2 * kH), 1e-6);
  }
}

// The ankle follows theta_r = 0.3 sin(2 pi 1.2 t) from rest at 0 (hybrid, the analytic
// back-end, hard slack). Without the running term only the end state is asked for,
// so the plan's angle is free on the way; with it the RMS error must be lower. No
// fixed factor: at this amplitude and frequency from rest the motor and the valves
// saturate, so how close any plan gets is the plant's limit, not the solver's. The
// cost it reports must be the cost of its trajectory including the running term.
TEST(TrackingCost, IlqgWithTheRunningTermTracksTheReference) {
  OptimalControlProblem p = test::paper_problem(State::Zero(), ActuatorSet::kHybrid);
  p.horizon = 100;
  const double w = 2.0 * std::numbers::pi * 1.2;
  for (int k = 0; k <= p.horizon; ++k) {
    const double t = k * test::kDt;
    p.cost.x_ref.push_back(State(0.3 * std::sin(w * t), 0.3 * w * std::cos(w * t), 0.0, 0.0, 0.0));
  }
  p.cost.x_des = p.cost.x_ref.back();
  OptimalControlProblem plain = p;
  p.cost.Wx_run = State(300.0, 0.5, 0.0, 0.0, 0.0);
  AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  const IlqgResult tracked = solve_ilqg(dynamics, p, test::zero_controls(p.horizon));
  const IlqgResult untracked = solve_ilqg(dynamics, plain, test::zero_controls(p.horizon));
  ASSERT_TRUE(is_converged(tracked.termination)) << to_string(tracked.termination);
  const double rms_tracked = tracking_rms(p, tracked.plan.states, kTheta);
  const double rms_plain = tracking_rms(p, untracked.plan.states, kTheta);
  EXPECT_LT(rms_tracked, rms_plain);
  std::printf("tracking RMS %.4f rad with the running term, %.4f without\n", rms_tracked, rms_plain);
  EXPECT_NEAR(tracked.cost, p.cost.total(tracked.plan.states, tracked.plan.controls), 1e-12 * tracked.cost);
  EXPECT_GT(tracking_cost(p, tracked.plan.states), 0.0);
  // The running term's weight is what changed: the plain plan's cost has none of it.
  EXPECT_NEAR(untracked.cost, plain.cost.total(untracked.plan.states, untracked.plan.controls), 1e-12 * untracked.cost);
  EXPECT_DOUBLE_EQ(tracking_cost(plain, untracked.plan.states), 0.0);
}

}  // namespace
}  // namespace has
