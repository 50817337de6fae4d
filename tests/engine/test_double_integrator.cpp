// The engine against a plant it has never seen: a discrete double integrator
// x = (position, velocity), u = force, with a quadratic cost that has state, control
// and cross terms and a terminal weight. Unconstrained (the box is far away), this is
// LQR: the optimum is u_k = -K_k x_k with K_k from the discrete Riccati recursion, and
// its cost is x0' P_0 x0. The test links has_engine only (tests/engine/CMakeLists.txt),
// so it also shows that the engine needs nothing of the ankle.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

#include "engine/augmented_lagrangian.h"
#include "engine/ilqg.h"
#include "engine/ilqg_solver.h"

namespace has::engine {
namespace {

using D = Dims<2, 1>;
using State = D::State;
using Control = D::Control;

constexpr double kH = 0.1;   // time step
constexpr int kSteps = 40;

class DoubleIntegrator final : public Plant<2, 1> {
 public:
  State step(const State& x, const Control& u) override { return A() * x + B() * u; }
  void linearize(const State&, const Control&, StateMatrix* a, ControlMatrix* b) override {
    *a = A();
    *b = B();
  }
  double dt() const override { return kH; }
  std::unique_ptr<Plant> clone() const override { return std::make_unique<DoubleIntegrator>(*this); }

  static StateMatrix A() { return (StateMatrix() << 1.0, kH, 0.0, 1.0).finished(); }
  static ControlMatrix B() { return (ControlMatrix() << 0.5 * kH * kH, kH).finished(); }
};

// l = x'Qx + u'Ru + 2 u'Sx, V_N = x'Px: every derivative of the cost interface non-zero.
struct LqCost final : Cost<2, 1> {
  D::StateMatrix Q = (D::StateMatrix() << 2.0, 0.3, 0.3, 0.5).finished();
  D::ControlHessian R = D::ControlHessian::Constant(0.7);
  D::FeedbackGain S = (D::FeedbackGain() << 0.2, 0.1).finished();
  D::StateMatrix P = (D::StateMatrix() << 5.0, 1.0, 1.0, 3.0).finished();

  double running(int, const State& x, const Control& u) const override {
    return x.dot(Q * x) + u.dot(R * u) + 2.0 * u.dot(S * x);
  }
  void running_derivatives(int, const State& x, const Control& u, KnotDerivatives<2, 1>* d) const override {
    d->lx = 2.0 * (Q * x + S.transpose() * u);
    d->lu = 2.0 * (R * u + S * x);
    d->lxx = 2.0 * Q;
    d->luu = 2.0 * R;
    d->lux = 2.0 * S;
  }
  double terminal(const State& x) const override { return x.dot(P * x); }
  void terminal_derivatives(const State& x, TerminalDerivatives<2, 1>* d) const override {
    d->Vx = 2.0 * P * x;
    d->Vxx = 2.0 * P;
  }
};

// The discrete Riccati recursion with a cross term: V_k(x) = x' P_k x.
struct Riccati {
  std::vector<D::FeedbackGain> K;  // u_k = -K_k x_k
  D::StateMatrix P0;
};
Riccati riccati(const LqCost& c) {
  const D::StateMatrix A = DoubleIntegrator::A();
  const D::ControlMatrix B = DoubleIntegrator::B();
  Riccati r;
  r.K.resize(kSteps);
  D::StateMatrix P = c.P;
  for (int k = kSteps - 1; k >= 0; --k) {
    const D::ControlHessian H = c.R + B.transpose() * P * B;
    const D::FeedbackGain G = B.transpose() * P * A + c.S;
    r.K[k] = H.ldlt().solve(G);
    P = c.Q + A.transpose() * P * A - G.transpose() * r.K[k];
    P = 0.5 * (P + P.transpose()).eval();
  }
  r.P0 = P;
  return r;
}

Problem<2, 1> problem(const LqCost& cost) {
  Problem<2, 1> p;
  p.x0 = State(1.3, -0.4);
  p.horizon = kSteps;
  p.cost = &cost;
  p.lower = Control(-1e6);  // the optimum's forces are O(1): never near the box
  p.upper = Control(1e6);
  return p;
}

// On an LQ problem the quadratic model is exact: a step is off only by what the
// Levenberg-Marquardt mu (1e-6 at first) changes, about 1e-8 of the force here, and
// the next step removes most of that. The default stopping test (a feedforward step
// below 1e-7 of |u| + 1) would stop before that next step, so the tests ask for
// 1e-13: the solve then ends at round-off, and 1e-9 (absolute, on costs of O(10) and
// forces of O(1)) is a margin over it; a missing or wrongly signed cost term (lx, lux,
// ...) or a wrong gain is off by O(0.1) or more.
constexpr double kTolerance = 1e-9;

IlqgOptions tight() {
  IlqgOptions options;
  options.gradient_tolerance = 1e-13;
  return options;
}

void expect_lqr_optimum(const IlqgResult<2, 1>& r, const LqCost& cost, const Problem<2, 1>& p) {
  const Riccati lqr = riccati(cost);
  EXPECT_TRUE(is_converged(r.termination)) << to_string(r.termination);
  EXPECT_NEAR(r.cost, p.x0.dot(lqr.P0 * p.x0), kTolerance);
  State x = p.x0;
  for (int k = 0; k < kSteps; ++k) {
    const Control u = -lqr.K[k] * x;
    ASSERT_NEAR(r.plan.controls[k][0], u[0], kTolerance) << "k = " << k;
    ASSERT_NEAR((r.plan.gains[k] + lqr.K[k]).cwiseAbs().maxCoeff(), 0.0, kTolerance) << "k = " << k;
    ASSERT_NEAR((r.plan.states[k] - x).cwiseAbs().maxCoeff(), 0.0, kTolerance) << "k = " << k;
    x = DoubleIntegrator::A() * x + DoubleIntegrator::B() * u;
  }
}

TEST(DoubleIntegrator, IlqgReachesTheRiccatiOptimum) {
  DoubleIntegrator plant;
  const LqCost cost;
  const Problem<2, 1> p = problem(cost);
  const IlqgResult<2, 1> r = solve_ilqg(plant, p, std::vector<Control>(kSteps, Control(0.25)), tight());
  expect_lqr_optimum(r, cost, p);
}

// From a state guess that is no rollout (gaps everywhere), FDDP ends at the same optimum.
TEST(DoubleIntegrator, FeasibilityDrivenSolveReachesTheRiccatiOptimum) {
  DoubleIntegrator plant;
  const LqCost cost;
  const Problem<2, 1> p = problem(cost);
  std::vector<State> guess(kSteps + 1);
  for (int k = 0; k <= kSteps; ++k) guess[k] = State(2.0 - 0.05 * k, 0.7);
  const IlqgResult<2, 1> r = solve_fddp(plant, p, guess, std::vector<Control>(kSteps, Control::Zero()), tight());
  expect_lqr_optimum(r, cost, p);
}

// The reported cost is the cost interface's total on the returned trajectory.
TEST(DoubleIntegrator, ReportedCostIsTheTrajectorysCost) {
  DoubleIntegrator plant;
  const LqCost cost;
  const Problem<2, 1> p = problem(cost);
  const IlqgResult<2, 1> r = solve_ilqg(plant, p, std::vector<Control>(kSteps, Control::Zero()));
  EXPECT_NEAR(r.cost, cost.total(r.plan.states, r.plan.controls), 1e-12);
  EXPECT_EQ(r.plan.states, rollout(plant, p.x0, r.plan.controls));
}

// The line search's prediction (engine/ilqg_solver.h predicted_decrease) is the quadratic
// model's decrease, and on an LQ problem that model is the cost itself: the first full
// step must lower the cost by exactly what was predicted, up to the Levenberg-Marquardt
// mu (1e-6 on a Q_uu of O(1), so a relative 1e-5 is a margin over it). A predicted
// decrease with the wrong sign of its quadratic term, or without its one half, is off
// by a factor of two or more; the Armijo rule judges every step by this number.
TEST(DoubleIntegrator, AFullStepLowersTheCostByThePredictedDecrease) {
  DoubleIntegrator plant;
  const LqCost cost;
  const Problem<2, 1> p = problem(cost);
  const IlqgResult<2, 1> r = solve_ilqg(plant, p, std::vector<Control>(kSteps, Control(0.25)), tight());
  ASSERT_GE(r.accepted_steps.size(), 1u);
  ASSERT_EQ(r.accepted_steps.size() + 1, r.cost_history.size());
  const AcceptedStep& first = r.accepted_steps.front();
  EXPECT_EQ(first.alpha, 1.0) << "an exact model needs no backtracking";
  EXPECT_TRUE(first.feasible);
  const double decrease = r.cost_history[0] - r.cost_history[1];
  ASSERT_GT(decrease, 0.0);
  EXPECT_NEAR(first.predicted, decrease, 1e-5 * decrease);
}

// A time-varying plant: the force's gain changes per knot (B_k = gain(k) B). Its
// step() and linearize() without a knot throw, so a solver that lost the knot fails.
class ScaledDoubleIntegrator final : public Plant<2, 1> {
 public:
  static double gain(int k) { return 1.0 + 0.5 * ((k % 3) - 1); }  // 0.5, 1, 1.5, ...
  State step_at(int k, const State& x, const Control& u) override {
    return DoubleIntegrator::A() * x + gain(k) * DoubleIntegrator::B() * u;
  }
  void linearize_at(int k, const State&, const Control&, StateMatrix* a, ControlMatrix* b) override {
    *a = DoubleIntegrator::A();
    *b = gain(k) * DoubleIntegrator::B();
  }
  State step(const State&, const Control&) override { throw std::logic_error("step without a knot"); }
  void linearize(const State&, const Control&, StateMatrix*, ControlMatrix*) override {
    throw std::logic_error("linearize without a knot");
  }
  double dt() const override { return kH; }
  std::unique_ptr<Plant> clone() const override { return std::make_unique<ScaledDoubleIntegrator>(*this); }
};

// The knot-indexed plant reaches the time-varying Riccati optimum (B_k in the
// recursion), to the same tolerance as the time-invariant one: the solver passes each
// knot's index to the step, the rollout and the linearisation.
TEST(DoubleIntegrator, AKnotIndexedPlantReachesItsTimeVaryingRiccatiOptimum) {
  ScaledDoubleIntegrator plant;
  const LqCost cost;
  const Problem<2, 1> p = problem(cost);
  const IlqgResult<2, 1> r = solve_ilqg(plant, p, std::vector<Control>(kSteps, Control(0.25)), tight());
  const D::StateMatrix A = DoubleIntegrator::A();
  std::vector<D::FeedbackGain> K(kSteps);
  D::StateMatrix P = cost.P;
  for (int k = kSteps - 1; k >= 0; --k) {
    const D::ControlMatrix B = ScaledDoubleIntegrator::gain(k) * DoubleIntegrator::B();
    const D::ControlHessian H = cost.R + B.transpose() * P * B;
    const D::FeedbackGain G = B.transpose() * P * A + cost.S;
    K[k] = H.ldlt().solve(G);
    P = cost.Q + A.transpose() * P * A - G.transpose() * K[k];
    P = 0.5 * (P + P.transpose()).eval();
  }
  EXPECT_TRUE(is_converged(r.termination)) << to_string(r.termination);
  EXPECT_NEAR(r.cost, p.x0.dot(P * p.x0), kTolerance);
  State x = p.x0;
  for (int k = 0; k < kSteps; ++k) {
    const Control u = -K[k] * x;
    ASSERT_NEAR(r.plan.controls[k][0], u[0], kTolerance) << "k = " << k;
    x = plant.step_at(k, x, u);
  }
}

// The LQ problem with one state row, position_10 >= b, where the unconstrained optimum
// is 0.3 below b: the row is active at the optimum, which is then the equality-
// constrained QP's, solved densely (states are linear in the controls). The augmented
// Lagrangian must land on it with its multiplier; its outer loop stops at a violation
// of 1e-10, which moves the O(1) forces by about that over the row's O(0.1) gain, so
// 1e-6 is a wide margin over convergence while a wrong sign of psi' (the row pushed
// the other way) or a missing psi'' leaves the forces O(0.1) off or the row violated.
TEST(DoubleIntegrator, AugmentedLagrangianReachesTheConstrainedQpOptimum) {
  DoubleIntegrator plant;
  const LqCost cost;
  const Problem<2, 1> p = problem(cost);
  const int knot = 10;
  // The states as X_k = M_k U + c_k.
  std::vector<Eigen::MatrixXd> M(kSteps + 1, Eigen::MatrixXd::Zero(2, kSteps));
  std::vector<State> c(kSteps + 1, p.x0);
  for (int k = 0; k < kSteps; ++k) {
    M[k + 1] = DoubleIntegrator::A() * M[k];
    M[k + 1].col(k) += DoubleIntegrator::B();
    c[k + 1] = DoubleIntegrator::A() * c[k];
  }
  // J = U'HU + 2g'U + const.
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(kSteps, kSteps);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(kSteps);
  for (int k = 0; k < kSteps; ++k) {
    H += M[k].transpose() * cost.Q * M[k];
    g += M[k].transpose() * cost.Q * c[k];
    H(k, k) += cost.R(0, 0);
    const Eigen::RowVectorXd SM = cost.S * M[k];
    H.row(k) += SM;  // 2 u_k S M_k U, symmetrised
    H.col(k) += SM.transpose();
    g[k] += (cost.S * c[k])(0);
  }
  H += M[kSteps].transpose() * cost.P * M[kSteps];
  g += M[kSteps].transpose() * cost.P * c[kSteps];
  const Eigen::VectorXd free_optimum = H.ldlt().solve(-g);
  const double b = (M[knot] * free_optimum)(0) + c[knot][0] + 0.3;
  // Stationarity 2HU + 2g - nu r = 0 with the row r'U = b - c_knot[0].
  const Eigen::VectorXd r = M[knot].row(0).transpose();
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(kSteps + 1, kSteps + 1);
  kkt.topLeftCorner(kSteps, kSteps) = 2.0 * H;
  kkt.topRightCorner(kSteps, 1) = -r;
  kkt.bottomLeftCorner(1, kSteps) = r.transpose();
  Eigen::VectorXd rhs(kSteps + 1);
  rhs << -2.0 * g, b - c[knot][0];
  const Eigen::VectorXd solution = kkt.partialPivLu().solve(rhs);

  LinearStateRow<2> row;
  row.a = State(1.0, 0.0);
  row.b = b;
  row.knot = knot;
  AugmentedLagrangianOptions options;
  options.violation_tolerance = 1e-10;
  options.ilqg = tight();
  const AugmentedLagrangianResult<2, 1> al =
      solve_augmented_lagrangian(plant, p, {row}, std::vector<Control>(kSteps, Control::Zero()), options);
  EXPECT_TRUE(al.converged);
  EXPECT_LE(al.violation, 1e-10);
  ASSERT_EQ(al.multipliers.size(), 1u);
  EXPECT_GT(solution[kSteps], 0.0);  // the row is active: a positive multiplier
  EXPECT_NEAR(al.multipliers[0], solution[kSteps], 1e-6 * (1.0 + solution[kSteps]));
  for (int k = 0; k < kSteps; ++k) ASSERT_NEAR(al.solve.plan.controls[k][0], solution[k], 1e-6) << "k = " << k;
  EXPECT_NEAR(al.base_cost, cost.total(al.solve.plan.states, al.solve.plan.controls), 1e-12);
}

// Feasible is not optimal. A row that holds everywhere (position_10 >= -100, the
// optimum's positions are O(1)) from a start that satisfies it, and inner solves capped
// at one Levenberg-Marquardt step with mu = 0.01: each step leaves the forces off by
// about mu / (Q_uu + mu), some 1e-2 of the way (Q_uu is O(1) here). The first outer
// iteration is then feasible but not optimal; the loop must go on from its plan until an
// inner solve converges, and end at the Riccati optimum. Stopping at the first feasible
// plan (the bug this catches) reports converged with the forces 1e-4 or more off.
TEST(DoubleIntegrator, AugmentedLagrangianGoesOnUntilTheInnerSolveConverges) {
  DoubleIntegrator plant;
  const LqCost cost;
  const Problem<2, 1> p = problem(cost);
  LinearStateRow<2> row;
  row.a = State(1.0, 0.0);
  row.b = -100.0;
  row.knot = 10;
  AugmentedLagrangianOptions options;
  options.ilqg = tight();
  options.ilqg.max_iterations = 1;
  options.ilqg.mu_initial = 1e-2;
  options.max_outer_iterations = 40;
  options.feasible_gain = 0.0;  // go on while anything is gained
  const AugmentedLagrangianResult<2, 1> al =
      solve_augmented_lagrangian(plant, p, {row}, std::vector<Control>(kSteps, Control::Zero()), options);
  EXPECT_TRUE(al.converged);
  EXPECT_GT(al.outer_iterations, 1);
  EXPECT_EQ(al.violation, 0.0);
  EXPECT_EQ(al.multipliers[0], 0.0);
  expect_lqr_optimum(al.solve, cost, p);

  // A feasible_gain no step can meet (the whole cost) ends the loop at the second
  // capped feasible iterate, unconverged: the continuation is bounded by what it gains.
  options.feasible_gain = 1.0;
  const AugmentedLagrangianResult<2, 1> bounded =
      solve_augmented_lagrangian(plant, p, {row}, std::vector<Control>(kSteps, Control::Zero()), options);
  EXPECT_FALSE(bounded.converged);
  EXPECT_EQ(bounded.outer_iterations, 2);
  EXPECT_GT(bounded.base_cost, al.base_cost);  // stopped short of the optimum, as asked
}

}  // namespace
}  // namespace has::engine
