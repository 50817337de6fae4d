// The muscle force of eq. (2) and the slack-string flag, against the equations.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "model/muscle.h"
#include "model/reference_dynamics.h"
#include "model/string_margins.h"
#include "distinct_plant.h"

namespace has {
namespace {

TEST(SlackFlag, HardFlagSwitchesExactlyAtZeroMargin) {
  EXPECT_EQ(slack_flag(SlackLaw::kHard, 0.01, 1e-12).h, 1.0);
  EXPECT_EQ(slack_flag(SlackLaw::kHard, 0.01, 0.0).h, 1.0);
  EXPECT_EQ(slack_flag(SlackLaw::kHard, 0.01, -1e-12).h, 0.0);
  EXPECT_EQ(slack_flag(SlackLaw::kHard, 0.01, -1e-12).dh_dmargin, 0.0);
}

TEST(SlackFlag, SmoothFlagIsLogisticOfTheMargin) {
  const double w = 0.02;
  for (double margin : {-0.1, -0.01, 0.0, 0.005, 0.3}) {
    const SlackFlag f = slack_flag(SlackLaw::kSmooth, w, margin);
    EXPECT_NEAR(f.h, 1.0 / (1.0 + std::exp(-margin / w)), 1e-15);
    const double step = 1e-7;
    const double slope = (slack_flag(SlackLaw::kSmooth, w, margin + step).h -
                          slack_flag(SlackLaw::kSmooth, w, margin - step).h) / (2 * step);
    EXPECT_NEAR(f.dh_dmargin, slope, 1e-6);
  }
  // Far from the boundary it is the hard flag, and never overflows.
  EXPECT_EQ(slack_flag(SlackLaw::kSmooth, w, 1e3).h, 1.0);
  EXPECT_EQ(slack_flag(SlackLaw::kSmooth, w, -1e3).h, 0.0);
}

TEST(MuscleForce, TautAndSlackOnBothSidesOfTheBoundary) {
  const PlantParameters p = paper_parameters();
  const double pressure = 0.4;  // eps = 0.2, L0 eps = 0.1: taut while length <= 0.1
  const double boundary = p.L0 * p.keps * pressure;
  const MuscleForce taut = muscle_force(p, 0, pressure, boundary - 1e-9);
  const MuscleForce slack = muscle_force(p, 0, pressure, boundary + 1e-9);
  EXPECT_EQ(taut.h, 1.0);
  EXPECT_EQ(slack.h, 0.0);
  EXPECT_EQ(slack.force, 0.0);
  const double expected =
      p.alpha * std::pow(1.0 - p.keps * pressure, 2) * pressure + p.beta * pressure + p.gamma;
  EXPECT_NEAR(taut.force, expected, 1e-12);
}

TEST(MuscleForce, PeaksAtTwoThirdsWithTableOne) {
  const PlantParameters p = paper_parameters();
  const double peak = 1.0 / (3.0 * p.keps);
  EXPECT_NEAR(peak, 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(muscle_curve(p, peak).dforce_dP, p.beta, 1e-12);  // only beta P still rises
  PlantParameters no_beta = p;
  no_beta.beta = 0.0;
  EXPECT_NEAR(muscle_curve(no_beta, peak).dforce_dP, 0.0, 1e-12);
  for (double delta : {-0.05, 0.05}) {
    EXPECT_LT(muscle_curve(no_beta, peak + delta).force, muscle_curve(no_beta, peak).force);
  }
  // About 30.3 N with beta: the pneumatic side's ~15 N m through r = 0.5.
  EXPECT_NEAR(muscle_curve(p, peak).force, 100.0 * 4.0 / 9.0 * 2.0 / 3.0 + 2.0 / 3.0, 1e-12);
}

TEST(MuscleForce, MuscleOneDrivesThetaUpAndMuscleTwoDown) {
  const PlantParameters p = paper_parameters();
  State one = State::Zero();
  one[kP1] = 0.5;  // taut at theta = 0 since eps > 0
  State two = State::Zero();
  two[kP2] = 0.5;
  EXPECT_GT(joint_torques(p, one).tau_a, 1.0);
  EXPECT_LT(joint_torques(p, two).tau_a, -1.0);
  EXPECT_NEAR(joint_torques(p, one).tau_a, -joint_torques(p, two).tau_a, 1e-12);
}

TEST(MuscleForce, StringGoesSlackWhenTheJointTurnsTowardsTheMuscle) {
  const PlantParameters p = paper_parameters();
  State x = State::Zero();
  x[kP1] = 0.4;  // L0 eps_1 = 0.1 = r theta at theta = 0.2
  x[kTheta] = 0.19;
  EXPECT_EQ(joint_torques(p, x).h1, 1.0);
  x[kTheta] = 0.21;
  EXPECT_EQ(joint_torques(p, x).h1, 0.0);
  EXPECT_EQ(joint_torques(p, x).tau_a, 0.0);
  // Turning the other way keeps muscle 1 taut and slackens muscle 2 (at zero pressure).
  x[kTheta] = -0.5;
  EXPECT_EQ(joint_torques(p, x).h1, 1.0);
  EXPECT_EQ(joint_torques(p, x).h2, 0.0);
}

TEST(MotorTorque, ProportionalToCurrentAndLimitedWhenAsked) {
  PlantParameters p = paper_parameters();
  State x = State::Zero();
  x[kCurrent] = 0.7;
  EXPECT_DOUBLE_EQ(joint_torques(p, x).tau_m, p.ki * 0.7);
  p.tau_m_max = 1.0;
  EXPECT_DOUBLE_EQ(joint_torques(p, x).tau_m, 1.0);
  x[kCurrent] = -0.7;
  EXPECT_DOUBLE_EQ(joint_torques(p, x).tau_m, -1.0);
}

TEST(ContinuousDynamics, MatchesEquationsOneToSeven) {
  const PlantParameters p = paper_parameters();
  const State x(0.3, -0.4, 0.6, 0.2, 0.5);
  const Control u(0.25, 0.75, -0.5);
  const State f = continuous_dynamics(p, x, u);
  const JointTorques t = joint_torques(p, x);
  EXPECT_DOUBLE_EQ(f[kTheta], x[kOmega]);
  EXPECT_NEAR(f[kOmega],
              (-p.mu * x[kOmega] - p.m * p.g * p.s * std::sin(x[kTheta]) + t.tau_a + t.tau_m) / p.I,
              1e-14);
  EXPECT_NEAR(f[kP1], (-p.Rp * 0.6 + 0.25) / p.Lp, 1e-15);
  EXPECT_NEAR(f[kP2], (-p.Rp * 0.2 + 0.75) / p.Lp, 1e-15);
  EXPECT_NEAR(f[kCurrent], (-p.Rm * 0.5 + p.vc - 0.5) / p.Lm, 1e-12);
}

// string_margins: the state-level margins the certificate constrains. Hand-computed on
// the distinct plant (L0 keps = 0.2867, r = 0.52), where a swapped sign (muscle 2 on
// +r theta), swapped pressures (P2 for muscle 1) or a dropped L0 change the numbers.
// The branch states put each string on each side of taut.
TEST(StringMargins, AreL0KepsPMinusAndPlusRThetaPerMuscle) {
  const PlantParameters p = test::distinct_parameters();
  const double l0_keps = p.L0 * p.keps;
  for (const State& x : test::branch_states()) {
    const std::array<double, 2> m = string_margins(p, x);
    EXPECT_NEAR(m[0], l0_keps * x[kP1] - p.r * x[kTheta], 1e-15);
    EXPECT_NEAR(m[1], l0_keps * x[kP2] + p.r * x[kTheta], 1e-15);
  }
  // The second branch state: string 1 slack (0.2867 * 0.1 - 0.52 * 0.4 = -0.1793), string
  // 2 taut (0.2867 * 0.7 + 0.208 = 0.4087).
  const std::array<double, 2> m = string_margins(p, test::branch_states()[1]);
  EXPECT_NEAR(m[0], -0.179330, 1e-6);
  EXPECT_NEAR(m[1], 0.408690, 1e-6);
}

}  // namespace
}  // namespace has
