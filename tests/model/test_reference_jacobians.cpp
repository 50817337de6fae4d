// The analytic Jacobians of both discrete schemes against central finite differences,
// at states where the slack flags are far from switching, for both flag laws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "distinct_plant.h"
#include "model/reference_dynamics.h"

namespace has {
namespace {

struct Case {
  SlackLaw law;
  DiscreteScheme scheme;
  bool distinct;  // test::distinct_parameters() and its branch states, else Table I
};

class ReferenceJacobians : public ::testing::TestWithParam<Case> {};

// Both strings taut, and one taut with the other slack (both slack cannot happen:
// the two margins add up to L0 keps (P1 + P2) >= 0).
std::vector<State> probe_states() {
  return {State(0.05, 0.3, 0.6, 0.5, 0.2), State(-0.4, -1.0, 0.0, 0.7, -0.5),
          State(0.6, 1.5, 0.1, 0.0, 0.9), State(-1.0, 1.7, 0.2, 0.3, 0.0)};
}

// Tolerance 1e-7: the central difference errs by h^2/6 times the third derivative
// (~1e-12 with alpha ~ 100) plus rounding eps |f| / h ~ 1e-16 * 1e2 / 1e-6 = 1e-8.
TEST_P(ReferenceJacobians, AgreeWithCentralDifferences) {
  PlantParameters p = GetParam().distinct ? test::distinct_parameters() : paper_parameters();
  p.slack = GetParam().law;
  if (!GetParam().distinct) p.slack_width = 0.05;
  const double dt = 0.01, h = 1e-6;
  const Control u(0.3, 0.6, -0.4);
  for (const State& x : GetParam().distinct ? test::branch_states() : probe_states()) {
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
    ::testing::Values(Case{SlackLaw::kHard, DiscreteScheme::kExplicitEuler, false},
                      Case{SlackLaw::kHard, DiscreteScheme::kMujocoEuler, false},
                      Case{SlackLaw::kSmooth, DiscreteScheme::kExplicitEuler, false},
                      Case{SlackLaw::kSmooth, DiscreteScheme::kMujocoEuler, false},
                      Case{SlackLaw::kHard, DiscreteScheme::kExplicitEuler, true},
                      Case{SlackLaw::kHard, DiscreteScheme::kMujocoEuler, true},
                      Case{SlackLaw::kSmooth, DiscreteScheme::kExplicitEuler, true},
                      Case{SlackLaw::kSmooth, DiscreteScheme::kMujocoEuler, true}));

// The probe states really put every branch in play (under the hard law): otherwise
// the tests above could not see a wrong branch.
TEST(DistinctPlant, TheBranchStatesActivateEveryBranch) {
  const PlantParameters p = test::distinct_parameters();
  int both_taut = 0, slack1 = 0, slack2 = 0, saturated_up = 0, saturated_down = 0, free_motor = 0;
  for (const State& x : test::branch_states()) {
    const JointTorques t = joint_torques(p, x);
    both_taut += t.h1 == 1.0 && t.h2 == 1.0;
    slack1 += t.h1 == 0.0;
    slack2 += t.h2 == 0.0;
    saturated_up += t.tau_m == p.tau_m_max;
    saturated_down += t.tau_m == -p.tau_m_max;
    free_motor += std::abs(t.tau_m) < p.tau_m_max;
  }
  EXPECT_GT(both_taut, 0);
  EXPECT_GT(slack1, 0);
  EXPECT_GT(slack2, 0);
  EXPECT_GT(saturated_up, 0);
  EXPECT_GT(saturated_down, 0);
  EXPECT_GT(free_motor, 0);
}

// Eqs. (1) to (7) written out here term by term, against continuous_dynamics, with the
// distinct parameters at every branch state: a swapped parameter (Lp for Rp, Lm for
// Rm), a lost gamma, or a flag from the wrong string changes a component by far more
// than the 1e-12 relative rounding allowed.
TEST(ReferenceEquations, ContinuousDynamicsIsEquationsOneToSeven) {
  const PlantParameters p = test::distinct_parameters();
  const Control u(0.37, 0.81, -0.58);
  for (const State& x : test::branch_states()) {
    const double theta = x[kTheta], omega = x[kOmega], P1 = x[kP1], P2 = x[kP2], i = x[kCurrent];
    const auto muscle = [&](double P, double length) {  // eq. (2), hard flag
      const double h = p.L0 * p.keps * P - length >= 0.0 ? 1.0 : 0.0;
      const double contraction = 1.0 - p.keps * P;
      return h * (p.alpha * contraction * contraction * P + p.beta * P + p.gamma);
    };
    const double tau_a = p.r * (muscle(P1, p.r * theta) - muscle(P2, -p.r * theta));  // eq. (3)
    const double tau_m = std::clamp(p.ki * i, -p.tau_m_max, p.tau_m_max);           // eq. (5)
    State expected;
    expected[kTheta] = omega;                                                       // eq. (7)
    expected[kOmega] =
        (tau_a + tau_m - p.mu * omega - p.m * p.g * p.s * std::sin(theta)) / p.I;   // eq. (6)
    expected[kP1] = (-p.Rp * P1 + u[kValve1]) / p.Lp;                               // eq. (1)
    expected[kP2] = (-p.Rp * P2 + u[kValve2]) / p.Lp;
    expected[kCurrent] = (-p.Rm * i + p.vc + u[kMotor]) / p.Lm;                     // eq. (4)
    const State f = continuous_dynamics(p, x, u);
    for (int k = 0; k < kStateDim; ++k)
      EXPECT_NEAR(f[k], expected[k], 1e-12 * std::max(1.0, std::abs(expected[k])))
          << "component " << k << " at x = " << x.transpose();
  }
}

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
