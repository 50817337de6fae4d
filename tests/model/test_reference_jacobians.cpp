// The analytic Jacobians of both discrete schemes against central finite differences,
// at states where the slack flags are far from switching, for both flag laws.
#include <gtest/gtest.h>

#include <vector>

#include "model/reference_dynamics.h"

namespace has {
namespace {

struct Case {
  SlackLaw law;
  DiscreteScheme scheme;
};

class ReferenceJacobians : public ::testing::TestWithParam<Case> {};

// Both strings taut, and one taut with the other slack (both slack cannot happen:
// the two margins add up to L0 keps (P1 + P2) >= 0).
std::vector<State> probe_states() {
  return {State(0.05, 0.3, 0.6, 0.5, 0.2), State(-0.4, -1.0, 0.0, 0.7, -0.5),
          State(0.6, 1.5, 0.1, 0.0, 0.9), State(-1.0, 1.7, 0.2, 0.3, 0.0)};
}

TEST_P(ReferenceJacobians, AgreeWithCentralDifferences) {
  PlantParameters p = paper_parameters();
  p.slack = GetParam().law;
  p.slack_width = 0.05;
  const double dt = 0.01, h = 1e-6;
  const Control u(0.3, 0.6, -0.4);
  for (const State& x : probe_states()) {
    StateMatrix A;
    ControlMatrix B;
    discrete_step(p, GetParam().scheme, dt, x, u, &A, &B);
    for (int j = 0; j < kStateDim; ++j) {
      State e = State::Zero();
      e[j] = h;
      const State column = (discrete_step(p, GetParam().scheme, dt, x + e, u) -
                            discrete_step(p, GetParam().scheme, dt, x - e, u)) / (2 * h);
      EXPECT_LT((A.col(j) - column).cwiseAbs().maxCoeff(), 1e-7) << "state column " << j
                                                                  << " at x = " << x.transpose();
    }
    for (int j = 0; j < kControlDim; ++j) {
      Control e = Control::Zero();
      e[j] = h;
      const State column = (discrete_step(p, GetParam().scheme, dt, x, u + e) -
                            discrete_step(p, GetParam().scheme, dt, x, u - e)) / (2 * h);
      EXPECT_LT((B.col(j) - column).cwiseAbs().maxCoeff(), 1e-7) << "control column " << j;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    BothLawsBothSchemes, ReferenceJacobians,
    ::testing::Values(Case{SlackLaw::kHard, DiscreteScheme::kExplicitEuler},
                      Case{SlackLaw::kHard, DiscreteScheme::kMujocoEuler},
                      Case{SlackLaw::kSmooth, DiscreteScheme::kExplicitEuler},
                      Case{SlackLaw::kSmooth, DiscreteScheme::kMujocoEuler}));

TEST(ReferenceSchemes, ExplicitEulerIsEquationEleven) {
  const PlantParameters p = paper_parameters();
  const State x(0.2, 0.1, 0.3, 0.4, 0.1);
  const Control u(0.5, 0.1, 0.2);
  const State next = discrete_step(p, DiscreteScheme::kExplicitEuler, 0.01, x, u);
  EXPECT_LT((next - (x + 0.01 * continuous_dynamics(p, x, u))).cwiseAbs().maxCoeff(), 1e-16);
}

TEST(ReferenceSchemes, MujocoSchemeUsesTheNewVelocityForTheAngle) {
  const PlantParameters p = paper_parameters();
  const State x(0.2, 0.1, 0.3, 0.4, 0.1);
  const Control u(0.5, 0.1, 0.2);
  const double dt = 0.01;
  const State next = discrete_step(p, DiscreteScheme::kMujocoEuler, dt, x, u);
  const JointTorques t = joint_torques(p, x);
  const double omega = x[kOmega] + dt * (t.tau_a + t.tau_m - p.mu * x[kOmega] -
                                         p.m * p.g * p.s * std::sin(x[kTheta])) / (p.I + dt * p.mu);
  EXPECT_NEAR(next[kOmega], omega, 1e-15);
  EXPECT_NEAR(next[kTheta], x[kTheta] + dt * omega, 1e-15);
}

}  // namespace
}  // namespace has
