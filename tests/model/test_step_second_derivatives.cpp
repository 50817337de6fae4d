// model/step_second_derivatives.h against central differences of the exact
// Jacobians (model/reference_dynamics.h): row j of the Hessian of lambda' F is
// d/dz_j (lambda' [A B]). Every parameter is distinct, non-zero and not 1, so a
// swapped or dropped factor shows; the probe states put each branch to work.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "model/step_second_derivatives.h"

namespace has {
namespace {

PlantParameters distinct_parameters(SlackLaw law) {
  PlantParameters p;
  p.Lp = 1.3; p.Rp = 0.7; p.alpha = 85.0; p.beta = 1.7; p.gamma = 0.4; p.keps = 0.45;
  p.r = 0.55; p.L0 = 0.6; p.Lm = 0.013; p.Rm = 1.2; p.vc = 0.02; p.ki = 1.8;
  p.tau_m_max = 2.5; p.I = 1.15; p.mu = 0.003; p.m = 1.4; p.s = 0.27; p.g = 9.7;
  p.slack = law;
  p.slack_width = 0.04;
  return p;
}

struct Probe {
  std::string what;
  State x;
  bool smooth_only;  // within a few widths of a kink: the hard flag jumps there
};

// String margins are 0.27 P1 - 0.55 theta and 0.27 P2 + 0.55 theta.
std::vector<Probe> probes() {
  return {{"both taut, motor free", State(0.1, 0.4, 0.6, 0.5, 0.5), false},
          {"string 1 slack, motor saturated", State(0.5, -1.1, 0.2, 0.7, 2.0), false},
          {"string 2 slack, motor saturated negative", State(-0.6, 0.9, 0.8, 0.1, -1.9), false},
          {"string 1 near its kink", State(0.2, 0.3, 0.45, 0.3, 0.7), true},
          {"string 2 just slack, near its kink", State(-0.05, -0.2, 0.7, 0.08, 0.3), true}};
}


// lambda' [A B] at (x, u): the gradient of lambda' F.
Eigen::Matrix<double, 1, kStepVariables> lambda_jacobian(const PlantParameters& p,
                                                         DiscreteScheme scheme, double dt,
                                                         const State& x, const Control& u,
                                                         const State& lambda) {
  StateMatrix A;
  ControlMatrix B;
  discrete_step(p, scheme, dt, x, u, &A, &B);
  Eigen::Matrix<double, 1, kStepVariables> g;
  g << lambda.transpose() * A, lambda.transpose() * B;
  return g;
}

struct Case {
  SlackLaw law;
  DiscreteScheme scheme;
};

class StepSecondDerivatives : public ::testing::TestWithParam<Case> {};

TEST_P(StepSecondDerivatives, AgreeWithCentralDifferencesOfTheExactJacobians) {
  const PlantParameters p = distinct_parameters(GetParam().law);
  const DiscreteScheme scheme = GetParam().scheme;
  const double dt = 0.013;
  const Control u(0.35, 0.65, -0.45);
  const State lambda(0.8, -1.3, 0.45, -0.6, 0.25);  // every component non-zero
  const double h = 1e-6;
  for (const Probe& probe : probes()) {
    if (probe.smooth_only && p.slack == SlackLaw::kHard) continue;
    const StepHessian H = step_hessian(p, scheme, dt, probe.x, u, lambda);
    EXPECT_LT((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-15) << probe.what;
    // The curvature terms are O(dt alpha) ~ 1; central differences of the Jacobian are
    // exact to O(h^2 * third derivative) ~ 1e-9 plus rounding eps |J| / h ~ 1e-10.
    for (int j = 0; j < kStepVariables; ++j) {
      Eigen::Matrix<double, kStepVariables, 1> dz = Eigen::Matrix<double, kStepVariables, 1>::Zero();
      dz[j] = h;
      const State xp = probe.x + dz.head<kStateDim>(), xm = probe.x - dz.head<kStateDim>();
      const Control up = u + dz.tail<kControlDim>(), um = u - dz.tail<kControlDim>();
      const Eigen::Matrix<double, 1, kStepVariables> row =
          (lambda_jacobian(p, scheme, dt, xp, up, lambda) -
           lambda_jacobian(p, scheme, dt, xm, um, lambda)) / (2.0 * h);
      EXPECT_LT((H.row(j) - row).cwiseAbs().maxCoeff(), 1e-7)
          << probe.what << ", row " << j << "\nexact " << H.row(j) << "\nfd    " << row;
    }
  }
}

TEST_P(StepSecondDerivatives, TheTestedBranchesHaveCurvature) {
  // Guards the test above against passing on zeros: the taut muscle's pressure and
  // gravity curve the step; for the smooth flag the slack side does too.
  const PlantParameters p = distinct_parameters(GetParam().law);
  const State lambda(0.8, -1.3, 0.45, -0.6, 0.25);
  const StepHessian H = step_hessian(p, GetParam().scheme, 0.013, probes()[0].x,
                                     Control(0.35, 0.65, -0.45), lambda);
  EXPECT_GT(std::abs(H(kTheta, kTheta)), 1e-4);
  EXPECT_GT(std::abs(H(kP1, kP1)), 1e-3);
  EXPECT_GT(std::abs(H(kP2, kP2)), 1e-3);
  EXPECT_EQ((H.bottomRightCorner<kControlDim, kControlDim>().cwiseAbs().maxCoeff()), 0.0);
  if (p.slack == SlackLaw::kSmooth) {
    const StepHessian K = step_hessian(p, GetParam().scheme, 0.013, probes()[3].x,
                                       Control(0.35, 0.65, -0.45), lambda);
    EXPECT_GT(std::abs(K(kTheta, kP1)), 1e-3) << "the flag's cross term near the kink";
  }
}

INSTANTIATE_TEST_SUITE_P(
    BothLawsBothSchemes, StepSecondDerivatives,
    ::testing::Values(Case{SlackLaw::kHard, DiscreteScheme::kExplicitEuler},
                      Case{SlackLaw::kHard, DiscreteScheme::kMujocoEuler},
                      Case{SlackLaw::kSmooth, DiscreteScheme::kExplicitEuler},
                      Case{SlackLaw::kSmooth, DiscreteScheme::kMujocoEuler}));

}  // namespace
}  // namespace has
