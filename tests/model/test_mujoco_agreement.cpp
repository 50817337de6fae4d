// The MuJoCo simulation of assets/ankle.xml (callbacks and mj_step) against the
// analytic reference with the MuJoCo scheme: 150 random bounded controls from several
// initial states, for both slack laws, every state component within 1e-9.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "distinct_plant.h"
#include "model/ankle_model.h"
#include "model/reference_dynamics.h"

namespace has {
namespace {

constexpr int kSteps = 150;

// How often each branch was active along the runs (reference states, hard law).
struct BranchCounts {
  int slack1 = 0, slack2 = 0, saturated = 0;
};

double max_disagreement(mjModel* m, const State& x0, std::mt19937* rng,
                        BranchCounts* seen = nullptr) {
  const PlantParameters p = read_plant_parameters(m);
  const ControlBounds bounds = read_control_bounds(m);
  DataPtr d(mj_makeData(m));
  write_state(m, x0, d.get());
  State x = x0;
  double worst = 0.0;
  for (int k = 0; k < kSteps; ++k) {
    Control u;
    for (int j = 0; j < kControlDim; ++j) {
      u[j] = std::uniform_real_distribution<double>(bounds.lower[j], bounds.upper[j])(*rng);
      d->ctrl[j] = u[j];
    }
    mj_step(m, d.get());
    x = discrete_step(p, DiscreteScheme::kMujocoEuler, m->opt.timestep, x, u);
    if (seen) {
      const JointTorques t = joint_torques(p, x);
      seen->slack1 += t.h1 < 0.5;
      seen->slack2 += t.h2 < 0.5;
      seen->saturated += std::abs(t.tau_m) >= p.tau_m_max;
    }
    worst = std::max(worst, (read_state(m, d.get()) - x).cwiseAbs().maxCoeff());
  }
  return worst;
}

std::vector<State> initial_states() {
  return {State(-0.7, 0.0, 0.0, 0.0, 0.0), State(-1.0, 1.7, 0.0, 0.0, 0.0),
          State(0.4, -0.8, 0.5, 0.1, 0.3), State(0.0, 0.0, 0.9, 0.9, -0.9),
          State(1.2, 2.5, 0.0, 0.6, 0.0)};
}

class MujocoAgreement : public ::testing::TestWithParam<SlackLaw> {};

TEST_P(MujocoAgreement, SimulationMatchesReferenceStepForStep) {
  ModelPtr m = load_ankle_model(default_model_path());
  PlantParameters p = read_plant_parameters(m.get());
  p.slack = GetParam();
  write_plant_parameters(p, m.get());
  std::mt19937 rng(2011);
  double worst = 0.0;
  for (const State& x0 : initial_states()) {
    for (int trial = 0; trial < 4; ++trial) worst = std::max(worst, max_disagreement(m.get(), x0, &rng));
  }
  RecordProperty("max_disagreement", std::to_string(worst));
  std::printf("largest |x_mujoco - x_reference| over all runs: %.3e\n", worst);
  EXPECT_LT(worst, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(BothSlackLaws, MujocoAgreement,
                         ::testing::Values(SlackLaw::kHard, SlackLaw::kSmooth));

// The same on the distinct plant (gamma != 0, Lp != Rp, a finite tau_m_max): a bias
// callback that reads the other string's length, or a motor limit applied wrongly,
// shows here. The runs must pass through every branch for that to hold. 1e-9 as
// above: both sides evaluate the same expressions in a different order.
TEST_P(MujocoAgreement, DistinctPlantMatchesThroughEveryBranch) {
  ModelPtr m = load_ankle_model(default_model_path());
  PlantParameters p = test::distinct_parameters();
  p.slack = GetParam();
  write_plant_parameters(p, m.get());
  std::mt19937 rng(1109);
  double worst = 0.0;
  BranchCounts seen;
  std::vector<State> starts = test::branch_states();
  for (const State& x0 : initial_states()) starts.push_back(x0);
  for (const State& x0 : starts) {
    for (int trial = 0; trial < 2; ++trial)
      worst = std::max(worst, max_disagreement(m.get(), x0, &rng, &seen));
  }
  std::printf("distinct plant: largest disagreement %.3e; steps with string 1 slack %d, "
              "string 2 slack %d, motor saturated %d\n",
              worst, seen.slack1, seen.slack2, seen.saturated);
  EXPECT_GT(seen.slack1, 0);
  EXPECT_GT(seen.slack2, 0);
  EXPECT_GT(seen.saturated, 0);
  EXPECT_LT(worst, 1e-9);
}

TEST(MujocoAgreement, ExplicitEulerDiffersFromMujocoSchemeByOrderDt) {
  // The paper's scheme is a different discretisation: it must not be confused with
  // MuJoCo's, and the gap must shrink with dt (both are first order).
  ModelPtr m = load_ankle_model(default_model_path());
  const PlantParameters p = read_plant_parameters(m.get());
  const Control u(0.2, 0.0, 0.5);
  auto gap = [&](double dt) {
    State a(-0.7, 0.0, 0.0, 0.0, 0.0), b = a;
    for (double t = 0.0; t < 1.0 - 1e-12; t += dt) {
      a = discrete_step(p, DiscreteScheme::kExplicitEuler, dt, a, u);
      b = discrete_step(p, DiscreteScheme::kMujocoEuler, dt, b, u);
    }
    return (a - b).cwiseAbs().maxCoeff();
  };
  EXPECT_GT(gap(0.01), 1e-4);
  EXPECT_LT(gap(0.001), 0.2 * gap(0.01));
}

TEST(MujocoCallbacks, LimitedControlsAreClampedLikeMujocoDoes) {
  ModelPtr m = load_ankle_model(default_model_path());
  DataPtr d(mj_makeData(m.get()));
  d->ctrl[kValve1] = 3.0;   // above the range [0, 1]
  d->ctrl[kMotor] = -7.0;   // below the range [-1, 1]
  mj_forward(m.get(), d.get());
  const PlantParameters p = read_plant_parameters(m.get());
  EXPECT_DOUBLE_EQ(d->act_dot[kValve1], 1.0 / p.Lp);
  EXPECT_DOUBLE_EQ(d->act_dot[kMotor], (p.vc - 1.0) / p.Lm);
}

}  // namespace
}  // namespace has
