// The analytic Jacobians of both discrete schemes against central finite differences,
// at states where the slack flags are far from switching, for both flag laws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "distinct_plant.h"
#include "model/muscle.h"
#include "model/reference_dynamics.h"

namespace has {
namespace {

double natural_flag(const JointTorques& t, int muscle) { return muscle == 0 ? t.h1 : t.h2; }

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

// The given law (one mode of the hard flag held, certify/mode_polish.h): where the given
// flags are the hard flags of the state it is the hard law, Jacobians included; where
// a flag is flipped, that string's force (and only it) is switched on or off whatever
// its margin. A given law that read the margin, or the wrong muscle's flag, fails here.
TEST(ReferenceEquations, GivenFlagsAreTheHardLawInThatModeAndIgnoreTheMargin) {
  PlantParameters hard = test::distinct_parameters();
  hard.slack = SlackLaw::kHard;
  const Control u(0.37, 0.58, 0.21);
  for (const State& x : test::branch_states()) {
    const JointTorques natural = joint_torques(hard, x);
    PlantParameters given = hard;
    given.slack = SlackLaw::kGiven;
    given.given_flags[0] = natural.h1;
    given.given_flags[1] = natural.h2;
    StateMatrix A_hard, A_given;
    ControlMatrix B_hard, B_given;
    const State step_hard =
        discrete_step(hard, DiscreteScheme::kExplicitEuler, 0.01, x, u, &A_hard, &B_hard);
    const State step_given =
        discrete_step(given, DiscreteScheme::kExplicitEuler, 0.01, x, u, &A_given, &B_given);
    EXPECT_EQ((step_hard - step_given).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((A_hard - A_given).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((B_hard - B_given).cwiseAbs().maxCoeff(), 0.0);
    for (int muscle = 0; muscle < 2; ++muscle) {
      PlantParameters flip = given;
      flip.given_flags[muscle] = 1.0 - flip.given_flags[muscle];
      const double pressure = x[muscle == 0 ? kP1 : kP2];
      const double curve = muscle_curve(hard, pressure).force;
      const double change = joint_torques(flip, x).tau_a - natural.tau_a;
      // tau_a = r (F1 - F2): muscle 1 adds +r F1 when switched on, muscle 2 -r F2.
      const double sign = (muscle == 0 ? 1.0 : -1.0) * (natural_flag(natural, muscle) > 0 ? -1.0 : 1.0);
      EXPECT_NEAR(change, sign * hard.r * curve, 1e-12 * std::abs(hard.r * curve));
    }
  }
}

}  // namespace
}  // namespace has
