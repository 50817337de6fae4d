// The box QP of the backward pass (engine/box_qp.h) against brute force: on random
// positive-definite 3x3 problems with random boxes (some entries pinned, lower ==
// upper) and warm starts outside the box, the projected-Newton answer equals the
// minimiser found by enumerating all 3^3 active sets, satisfies KKT, and is no worse
// than any of many random feasible points. An indefinite free block is reported.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>

#include <Eigen/Cholesky>

#include "engine/box_qp.h"
#include "model/plant_types.h"

namespace has {
namespace {

// The engine's box QP at the ankle's three controls.
using ControlHessian = engine::BoxHessian<kControlDim>;
using ControlMask = engine::BoxMask<kControlDim>;
using BoxQpResult = engine::BoxQpResult<kControlDim>;
using engine::BoxQpStatus;
using engine::restrict_to_free;
using engine::solve_box_qp;

double objective(const ControlHessian& H, const Control& g, const Control& x) {
  return 0.5 * x.dot(H * x) + g.dot(x);
}

// The gradient with the components held by a bound (at it, pointing outward) and the
// pinned ones zeroed: zero exactly at a KKT point.
Control projected_gradient(const ControlHessian& H, const Control& g, const Control& lower,
                           const Control& upper, const Control& x) {
  Control grad = g + H * x;
  for (int k = 0; k < kControlDim; ++k) {
    const bool pinned = lower[k] == upper[k];
    const bool held_low = x[k] <= lower[k] && grad[k] > 0.0;
    const bool held_high = x[k] >= upper[k] && grad[k] < 0.0;
    if (pinned || held_low || held_high) grad[k] = 0.0;
  }
  return grad;
}

// Enumerates every assignment of {at lower, at upper, free} to the three controls,
// solves the free block exactly, and keeps the feasible KKT points; for a positive
// definite H the cheapest of them is the unique minimiser.
std::optional<Control> brute_force(const ControlHessian& H, const Control& g, const Control& lower,
                                   const Control& upper) {
  std::optional<Control> best;
  double best_value = std::numeric_limits<double>::infinity();
  for (int code = 0; code < 27; ++code) {
    int c = code;
    int role[kControlDim];  // 0 lower, 1 upper, 2 free
    for (int k = 0; k < kControlDim; ++k, c /= 3) role[k] = c % 3;
    Control x = Control::Zero();
    ControlMask free{};
    bool skip = false;
    for (int k = 0; k < kControlDim; ++k) {
      if (lower[k] == upper[k] && role[k] != 0) skip = true;  // pinned: one assignment only
      free[k] = role[k] == 2;
      x[k] = role[k] == 0 ? lower[k] : role[k] == 1 ? upper[k] : 0.0;
    }
    if (skip) continue;
    // Free block: H_ff x_f = -(g_f + H_fc x_c), via the identity-padded Hessian.
    Control rhs = -(g + H * x);
    for (int k = 0; k < kControlDim; ++k) if (!free[k]) rhs[k] = 0.0;
    const Control dx = restrict_to_free(H, free).ldlt().solve(rhs);
    x += dx;
    const Control grad = g + H * x;
    bool ok = true;
    for (int k = 0; k < kControlDim; ++k) {
      if (x[k] < lower[k] - 1e-12 || x[k] > upper[k] + 1e-12) ok = false;
      if (lower[k] == upper[k]) continue;
      if (role[k] == 0 && grad[k] < -1e-9) ok = false;  // at lower, must not want to go up
      if (role[k] == 1 && grad[k] > 1e-9) ok = false;   // at upper, must not want to go down
    }
    if (!ok) continue;
    const double value = objective(H, g, x);
    if (value < best_value) {
      best_value = value;
      best = x;
    }
  }
  return best;
}

struct RandomProblem {
  ControlHessian H;
  Control g, lower, upper, warm;
};

RandomProblem random_problem(std::mt19937* rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  RandomProblem p;
  ControlHessian A;
  for (int i = 0; i < kControlDim; ++i)
    for (int j = 0; j < kControlDim; ++j) A(i, j) = normal(*rng);
  p.H = A * A.transpose() + 0.05 * ControlHessian::Identity();
  for (int k = 0; k < kControlDim; ++k) {
    p.g[k] = 3.0 * normal(*rng);
    p.lower[k] = -2.0 + 3.0 * uniform(*rng);
    p.upper[k] = uniform(*rng) < 0.2 ? p.lower[k] : p.lower[k] + 2.0 * uniform(*rng);
    p.warm[k] = -6.0 + 12.0 * uniform(*rng);  // usually outside the box
  }
  return p;
}

TEST(BoxQp, MatchesEnumerationOfActiveSetsOnRandomProblems) {
  std::mt19937 rng(14);
  int pinned_seen = 0, bound_active_seen = 0, outside_warm_seen = 0;
  double worst_error = 0.0, worst_kkt = 0.0;
  for (int trial = 0; trial < 3000; ++trial) {
    const RandomProblem p = random_problem(&rng);
    const std::optional<Control> expected = brute_force(p.H, p.g, p.lower, p.upper);
    ASSERT_TRUE(expected.has_value()) << "trial " << trial;
    const BoxQpResult r = solve_box_qp(p.H, p.g, p.lower, p.upper, p.warm);
    ASSERT_EQ(r.status, BoxQpStatus::kConverged) << "trial " << trial;

    // Inside the box, pinned entries exactly at their value.
    for (int k = 0; k < kControlDim; ++k) {
      EXPECT_GE(r.x[k], p.lower[k]) << "trial " << trial;
      EXPECT_LE(r.x[k], p.upper[k]) << "trial " << trial;
      if (p.lower[k] == p.upper[k]) {
        EXPECT_EQ(r.x[k], p.lower[k]) << "trial " << trial;
        EXPECT_FALSE(r.free[k]) << "a pinned control is never free, trial " << trial;
        ++pinned_seen;
      }
      if (p.warm[k] < p.lower[k] || p.warm[k] > p.upper[k]) ++outside_warm_seen;
      if (p.lower[k] < p.upper[k] && (r.x[k] == p.lower[k] || r.x[k] == p.upper[k]))
        ++bound_active_seen;
    }
    const double error = (r.x - *expected).cwiseAbs().maxCoeff();
    const double kkt = projected_gradient(p.H, p.g, p.lower, p.upper, r.x).norm();
    worst_error = std::max(worst_error, error);
    worst_kkt = std::max(worst_kkt, kkt);
    EXPECT_LT(error, 1e-8) << "trial " << trial;
    EXPECT_LT(kkt, 1e-8) << "trial " << trial;
  }
  // The random problems did exercise the interesting cases.
  EXPECT_GT(pinned_seen, 500);
  EXPECT_GT(bound_active_seen, 1000);
  EXPECT_GT(outside_warm_seen, 3000);
  std::printf("worst |x - brute force| %.2e, worst projected gradient %.2e\n", worst_error, worst_kkt);
}

TEST(BoxQp, NoRandomFeasiblePointIsBetter) {
  // A check independent of any optimality condition: sample the box densely.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const RandomProblem p = random_problem(&rng);
    const BoxQpResult r = solve_box_qp(p.H, p.g, p.lower, p.upper, p.warm);
    ASSERT_EQ(r.status, BoxQpStatus::kConverged);
    const double value = objective(p.H, p.g, r.x);
    for (int sample = 0; sample < 2000; ++sample) {
      Control y;
      for (int k = 0; k < kControlDim; ++k) {
        // A quarter of the samples on a face of the box, where the optima often are.
        const double t = uniform(rng);
        const double s = t < 0.125 ? 0.0 : t > 0.875 ? 1.0 : uniform(rng);
        y[k] = p.lower[k] + s * (p.upper[k] - p.lower[k]);
      }
      ASSERT_GE(objective(p.H, p.g, y), value - 1e-12) << "trial " << trial << " sample " << sample;
    }
  }
}

TEST(BoxQp, UnconstrainedInteriorSolutionIsTheNewtonPoint) {
  ControlHessian H;
  H << 4.0, 1.0, 0.5, 1.0, 3.0, 0.2, 0.5, 0.2, 2.0;
  const Control g(0.3, -0.4, 0.1);
  const Control big = Control::Constant(100.0);
  const BoxQpResult r = solve_box_qp(H, g, -big, big, Control::Zero());
  EXPECT_EQ(r.status, BoxQpStatus::kConverged);
  EXPECT_LT((r.x - H.ldlt().solve(-g)).norm(), 1e-12);
  for (bool f : r.free) EXPECT_TRUE(f);
}

TEST(BoxQp, AllPinnedControlsConvergeToThePinWithoutIterating) {
  const ControlHessian H = ControlHessian::Identity();
  const Control pin(0.25, 0.0, -0.5);
  const BoxQpResult r = solve_box_qp(H, Control(1.0, -1.0, 1.0), pin, pin, Control(3.0, 3.0, 3.0));
  EXPECT_EQ(r.status, BoxQpStatus::kConverged);
  EXPECT_EQ(r.x, pin);
  for (bool f : r.free) EXPECT_FALSE(f);
}

// eigenvalues 3, -1, 1: indefinite in the (x0, x1) plane.
ControlHessian indefinite_hessian() {
  ControlHessian H;
  H << 1.0, 2.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 1.0;
  return H;
}

TEST(BoxQp, IndefiniteFreeBlockIsReported) {
  const Control lower = Control::Constant(-1.0), upper = Control::Constant(1.0);
  const BoxQpResult r =
      solve_box_qp(indefinite_hessian(), Control(0.1, -0.2, 0.3), lower, upper, Control::Zero());
  EXPECT_EQ(r.status, BoxQpStatus::kNotPositiveDefinite);
}

TEST(BoxQp, IndefiniteDirectionThatIsPinnedIsHarmless) {
  // With x1 pinned the free block is the (x0, x2) identity: a well-posed QP.
  const Control lower(-1.0, 0.0, -1.0), upper(1.0, 0.0, 1.0);
  const BoxQpResult r =
      solve_box_qp(indefinite_hessian(), Control(0.1, -0.2, 0.3), lower, upper, Control(5.0, 5.0, 5.0));
  EXPECT_EQ(r.status, BoxQpStatus::kConverged);
  EXPECT_LT((r.x - Control(-0.1, 0.0, -0.3)).norm(), 1e-12);
}

TEST(BoxQp, RestrictToFreeKeepsTheFreeBlockAndPadsWithIdentity) {
  ControlHessian H;
  H << 4.0, 1.0, 0.5, 1.0, 3.0, 0.2, 0.5, 0.2, 2.0;
  const ControlHessian R = restrict_to_free(H, ControlMask{true, false, true});
  ControlHessian expected;
  expected << 4.0, 0.0, 0.5, 0.0, 1.0, 0.0, 0.5, 0.0, 2.0;
  EXPECT_EQ(R, expected);
}

// The backward pass's gains, K = -restrict_to_free(Q_uu)^-1 Q_ux with the fixed rows
// zeroed, are solved with the QP's factor by hand-written substitution: it must agree
// with an independent LDLT solve for a 3x5 right-hand side and for a vector, on
// random free sets (a transposed or half-applied factor would differ at O(1)).
TEST(BoxQp, SolveWithFactorMatchesAnIndependentSolveOfTheFreeBlock) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const RandomProblem p = random_problem(&rng);
    ControlMask free{};
    for (int k = 0; k < kControlDim; ++k) free[k] = ((trial >> k) & 1) == 0;
    const ControlHessian R = restrict_to_free(p.H, free);
    engine::CholeskyFactor<kControlDim> factor;
    engine::cholesky<kControlDim>(R, &factor);
    ASSERT_TRUE(factor.ok);
    Eigen::Matrix<double, kControlDim, 5> rhs;
    for (int i = 0; i < kControlDim; ++i)
      for (int j = 0; j < 5; ++j) rhs(i, j) = free[i] ? 2.5 * normal(rng) : 0.0;
    const Eigen::Matrix<double, kControlDim, 5> expected = R.ldlt().solve(rhs);
    Eigen::Matrix<double, kControlDim, 5> X = rhs;
    engine::solve_with_factor<kControlDim>(factor, &X);
    // Relative to the solution's size, at the conditioning of H (>= 0.05 * I).
    EXPECT_LT((X - expected).norm(), 1e-10 * (1.0 + expected.norm())) << "trial " << trial;
    for (int i = 0; i < kControlDim; ++i) {
      if (free[i]) continue;
      EXPECT_EQ(X.row(i).norm(), 0.0) << "fixed row " << i << ", trial " << trial;
    }
    Control v = rhs.col(2);
    engine::solve_with_factor<kControlDim>(factor, &v);
    EXPECT_LT((v - expected.col(2)).norm(), 1e-10 * (1.0 + expected.col(2).norm()));
  }
}

}  // namespace
}  // namespace has
