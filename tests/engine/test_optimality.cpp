// First-order optimality of what ILQG returns, checked from outside the solver:
//  - on the paper's problem with the differentiable (smooth, width 0.05) slack law,
//    the gradient of the total cost J(u_0 .. u_{N-1}) by central finite differences
//    through whole rollouts, projected onto the box, nearly vanishes at the solution
//    (relative to the same measure at the zero start);
//  - on a linear plant (a test double of DynamicsModel) the problem is an exact
//    least-squares one: ILQG must return its closed-form minimiser, and with an active
//    box a point satisfying KKT with the exact gradient.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <memory>
#include <tuple>

#include "ankle/ilqg.h"
#include "paper_problem.h"

namespace has {
namespace {

using test::kCase1;
using test::kCase2;

constexpr double kWidth = 0.05;
constexpr double kAtBound = 1e-9;

// dJ/du for every control, by central differences through whole rollouts.
std::vector<Control> fd_gradient(DynamicsModel& dynamics, const OptimalControlProblem& problem,
                                 const std::vector<Control>& controls) {
  constexpr double h = 1e-6;
  std::vector<Control> grad(controls.size(), Control::Zero());
  std::vector<Control> u = controls;
  for (size_t k = 0; k < u.size(); ++k) {
    for (int j = 0; j < kControlDim; ++j) {
      const double saved = u[k][j];
      u[k][j] = saved + h;
      const double plus = problem.cost.total(rollout(dynamics, problem.x0, u), u);
      u[k][j] = saved - h;
      const double minus = problem.cost.total(rollout(dynamics, problem.x0, u), u);
      u[k][j] = saved;
      grad[k][j] = (plus - minus) / (2.0 * h);
    }
  }
  return grad;
}

// The gradient with masked components and components held by a bound (at it, the
// gradient pointing outward) zeroed; its norm is zero at a KKT point.
double projected_gradient_norm(const OptimalControlProblem& problem,
                               const std::vector<Control>& controls,
                               const std::vector<Control>& grad) {
  const ControlBounds box = problem.bounds;
  double sum = 0.0;
  for (size_t k = 0; k < controls.size(); ++k) {
    for (int j = 0; j < kControlDim; ++j) {
      if (!control_enabled(problem.actuators, j)) continue;
      const double u = controls[k][j], g = grad[k][j];
      if (u <= box.lower[j] + kAtBound && g > 0.0) continue;
      if (u >= box.upper[j] - kAtBound && g < 0.0) continue;
      sum += g * g;
    }
  }
  return std::sqrt(sum);
}

using Params = std::tuple<State, ActuatorSet>;
class FirstOrderOptimality : public ::testing::TestWithParam<Params> {};

TEST_P(FirstOrderOptimality, ProjectedFiniteDifferenceGradientVanishesAtConvergence) {
  const auto& [x0, set] = GetParam();
  const OptimalControlProblem problem = test::paper_problem(x0, set);
  AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kSmooth, kWidth);
  IlqgOptions tight;
  tight.cost_tolerance = 1e-14;
  tight.gradient_tolerance = 1e-11;
  tight.max_iterations = 1000;
  const IlqgResult r = solve_ilqg(dynamics, problem, test::zero_controls(), tight);
  EXPECT_TRUE(is_converged(r.termination)) << to_string(r.termination);

  const std::vector<Control> start = test::zero_controls();
  const double initial =
      projected_gradient_norm(problem, start, fd_gradient(dynamics, problem, start));
  const double final_norm =
      projected_gradient_norm(problem, r.plan.controls, fd_gradient(dynamics, problem, r.plan.controls));
  ASSERT_GT(initial, 1.0) << "the zero start should be far from optimal";
  const double ratio = final_norm / initial;
  std::printf("%-16s cost %.6e  |Pg| start %.3e  final %.3e  ratio %.2e  (%d it, %s)\n",
              test::label(x0, set).c_str(), r.cost, initial, final_norm, ratio, r.iterations,
              std::string(to_string(r.termination)).c_str());
  RecordProperty("ratio", std::to_string(ratio));
  EXPECT_LT(ratio, 1e-3);
}

std::string param_name(const ::testing::TestParamInfo<Params>& info) {
  return test::case_name(std::get<0>(info.param)) + "_" +
         std::string(to_string(std::get<1>(info.param)));
}

INSTANTIATE_TEST_SUITE_P(SmoothPaperProblem, FirstOrderOptimality,
                         ::testing::Combine(::testing::Values(kCase1, kCase2),
                                            ::testing::ValuesIn(test::kAllSets)),
                         param_name);

// x+ = A x + B u: a DynamicsModel whose ILQG problem is exactly quadratic.
class LinearDynamics final : public DynamicsModel {
 public:
  LinearDynamics(const StateMatrix& A, const ControlMatrix& B) : A_(A), B_(B) {}
  State step(const State& x, const Control& u) override { return A_ * x + B_ * u; }
  void linearize(const State&, const Control&, StateMatrix* A, ControlMatrix* B) override {
    *A = A_;
    *B = B_;
  }
  double dt() const override { return test::kDt; }
  void set_slack(SlackLaw, double) override {}
  std::unique_ptr<DynamicsModel> clone_model() const override {
    return std::make_unique<LinearDynamics>(*this);
  }

 private:
  StateMatrix A_;
  ControlMatrix B_;
};

// The ankle linearised at a state where both strings are taut and all three controls
// act, so the linear plant is a fair stand-in with the same structure.
LinearDynamics ankle_linearisation() {
  AnalyticDynamics ankle = test::analytic_dynamics(SlackLaw::kSmooth, kWidth);
  StateMatrix A;
  ControlMatrix B;
  ankle.linearize(State(-0.2, 0.3, 0.5, 0.4, 0.1), Control(0.3, 0.2, 0.1), &A, &B);
  return LinearDynamics(A, B);
}

// The exact gradient of J(U) for the linear plant, as a stacked vector.
struct LinearQuadratic {
  Eigen::MatrixXd G;  // x_N = a + G U
  Eigen::VectorXd a;
  Eigen::MatrixXd hessian;  // of J in U
  Eigen::VectorXd linear;   // J = 0.5 U' hessian U + linear' U + const

  LinearQuadratic(const StateMatrix& A, const ControlMatrix& B, const OptimalControlProblem& p) {
    const int n = p.horizon;
    G.resize(kStateDim, kControlDim * n);
    StateMatrix power = StateMatrix::Identity();  // A^(N-1-k), built from the back
    for (int k = n - 1; k >= 0; --k) {
      G.block(0, kControlDim * k, kStateDim, kControlDim) = power * B;
      power = power * A;
    }
    a = power * p.x0 - p.cost.x_des;  // power is A^N here
    const Eigen::MatrixXd Wx = p.cost.Wx.asDiagonal();
    Eigen::VectorXd wu(kControlDim * n);
    for (int k = 0; k < n; ++k) wu.segment(kControlDim * k, kControlDim) = p.cost.Wu;
    hessian = 2.0 * G.transpose() * Wx * G;
    hessian.diagonal() += 2.0 * p.cost.dt * wu;
    linear = 2.0 * G.transpose() * Wx * a;
  }
  Eigen::VectorXd gradient(const Eigen::VectorXd& U) const { return hessian * U + linear; }
};

Eigen::VectorXd stack(const std::vector<Control>& controls) {
  Eigen::VectorXd U(kControlDim * controls.size());
  for (size_t k = 0; k < controls.size(); ++k) U.segment(kControlDim * k, kControlDim) = controls[k];
  return U;
}

TEST(LinearQuadraticOptimality, UnconstrainedSolutionIsTheLeastSquaresMinimiser) {
  LinearDynamics plant = ankle_linearisation();
  OptimalControlProblem problem = test::paper_problem(kCase1, ActuatorSet::kHybrid);
  problem.horizon = 40;
  problem.bounds.lower = Control::Constant(-1e6);
  problem.bounds.upper = Control::Constant(1e6);
  StateMatrix A;
  ControlMatrix B;
  plant.linearize(State::Zero(), Control::Zero(), &A, &B);
  const LinearQuadratic lq(A, B, problem);
  const Eigen::VectorXd exact = lq.hessian.ldlt().solve(-lq.linear);

  const IlqgResult r = solve_ilqg(plant, problem, test::zero_controls(40));
  EXPECT_TRUE(is_converged(r.termination)) << to_string(r.termination);
  EXPECT_LE(r.iterations, 10) << "a quadratic problem needs a few (regularised) Newton steps";
  const Eigen::VectorXd U = stack(r.plan.controls);
  const double exact_cost = problem.cost.total(rollout(plant, problem.x0, test::zero_controls(40)),
                                               test::zero_controls(40)) +
                            0.5 * exact.dot(lq.hessian * exact) + lq.linear.dot(exact);
  EXPECT_LT((U - exact).norm(), 1e-6 * exact.norm());
  EXPECT_NEAR(r.cost, exact_cost, 1e-9 * exact_cost);
}

TEST(LinearQuadraticOptimality, BoxedSolutionSatisfiesKkt) {
  // The paper's box (masked motor too): now many controls sit at a bound.
  LinearDynamics plant = ankle_linearisation();
  for (ActuatorSet set : test::kAllSets) {
    OptimalControlProblem problem = test::paper_problem(0.1 * kCase2, set);
    problem.horizon = 60;
    StateMatrix A;
    ControlMatrix B;
    plant.linearize(State::Zero(), Control::Zero(), &A, &B);
    const LinearQuadratic lq(A, B, problem);
    IlqgOptions tight;
    tight.cost_tolerance = 1e-14;
    tight.max_iterations = 500;
    const IlqgResult r = solve_ilqg(plant, problem, test::zero_controls(60), tight);
    EXPECT_TRUE(is_converged(r.termination)) << to_string(r.termination);
    const Eigen::VectorXd g = lq.gradient(stack(r.plan.controls));
    std::vector<Control> grad(60);
    for (int k = 0; k < 60; ++k) grad[k] = g.segment(kControlDim * k, kControlDim);
    const double initial =
        projected_gradient_norm(problem, test::zero_controls(60), [&] {
          const Eigen::VectorXd g0 = lq.gradient(Eigen::VectorXd::Zero(3 * 60));
          std::vector<Control> out(60);
          for (int k = 0; k < 60; ++k) out[k] = g0.segment(kControlDim * k, kControlDim);
          return out;
        }());
    const double final_norm = projected_gradient_norm(problem, r.plan.controls, grad);
    int at_bound = 0;
    for (const Control& u : r.plan.controls)
      for (int j = 0; j < kControlDim; ++j)
        if (control_enabled(set, j) && (u[j] == problem.bounds.lower[j] || u[j] == problem.bounds.upper[j]))
          ++at_bound;
    int enabled = 0;
    for (int j = 0; j < kControlDim; ++j) enabled += control_enabled(set, j) ? 60 : 0;
    std::printf("linear plant, %-9s: %d of %d controls at a bound, |Pg| %.2e -> %.2e\n",
                std::string(to_string(set)).c_str(), at_bound, enabled, initial, final_norm);
    EXPECT_GT(at_bound, 5) << "the box should be active for this test to mean something";
    EXPECT_LT(final_norm, 1e-6 * initial) << to_string(set);
  }
}

}  // namespace
}  // namespace has
