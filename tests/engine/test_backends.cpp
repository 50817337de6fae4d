// The two dynamics back-ends (engine/analytic_dynamics.h with the MuJoCo scheme,
// engine/mujoco_dynamics.h) are the same plant: one step and its Jacobians agree,
// and ILQG through either reaches the same optimal cost from the same start.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include "ankle/analytic_dynamics.h"
#include "ankle/best_optimum.h"
#include "ankle/ilqg.h"
#include "ankle/mujoco_dynamics.h"
#include "model/string_margins.h"
#include "paper_problem.h"
#include "../model/distinct_plant.h"

namespace has {
namespace {

using test::kCase1;
using test::kCase2;

// States whose string margins are all at least 0.05 away from the switch, so MuJoCo's
// finite differences (1e-6) never straddle the hard flag's jump.
std::vector<State> states_away_from_the_switch() {
  const PlantParameters p = test::nominal_parameters();
  std::vector<State> states = {kCase1, kCase2, State(0.4, -0.8, 0.5, 0.1, 0.3),
                               State(0.0, 0.0, 0.9, 0.9, -0.9), State(1.2, 2.5, 0.0, 0.6, 0.0)};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  while (states.size() < 25) {
    const State x(1.2 * u(rng), 2.0 * u(rng), 0.5 + 0.5 * u(rng), 0.5 + 0.5 * u(rng), u(rng));
    const std::array<double, 2> m = string_margins(p, x);
    if (std::abs(m[0]) > 0.05 && std::abs(m[1]) > 0.05) states.push_back(x);
  }
  return states;
}

class BackendAgreement : public ::testing::TestWithParam<SlackLaw> {};

TEST_P(BackendAgreement, OneStepAndItsJacobiansAgree) {
  const SlackLaw law = GetParam();
  AnalyticDynamics analytic = test::analytic_dynamics(law, 0.02, DiscreteScheme::kMujocoEuler);
  MujocoDynamics mujoco(test::ankle_model(), test::kDt);
  mujoco.set_slack(law, 0.02);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst_state = 0.0, worst_A = 0.0, worst_B = 0.0;
  for (const State& x : states_away_from_the_switch()) {
    for (int trial = 0; trial < 4; ++trial) {
      const Control u(unit(rng), unit(rng), 2.0 * unit(rng) - 1.0);
      const State step_a = analytic.step(x, u);
      const State step_m = mujoco.step(x, u);
      StateMatrix Aa, Am;
      ControlMatrix Ba, Bm;
      analytic.linearize(x, u, &Aa, &Ba);
      mujoco.linearize(x, u, &Am, &Bm);
      EXPECT_EQ(mujoco.step(x, u), step_m) << "linearizing leaves no state behind";
      worst_state = std::max(worst_state, (step_a - step_m).cwiseAbs().maxCoeff());
      worst_A = std::max(worst_A, (Aa - Am).cwiseAbs().maxCoeff());
      worst_B = std::max(worst_B, (Ba - Bm).cwiseAbs().maxCoeff());
    }
  }
  std::printf("%s law: worst |x+| %.2e, |A| %.2e, |B| %.2e\n",
              law == SlackLaw::kHard ? "hard" : "smooth", worst_state, worst_A, worst_B);
  EXPECT_LT(worst_state, 1e-12);
  EXPECT_LT(worst_A, 1e-5);
  EXPECT_LT(worst_B, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(BothSlackLaws, BackendAgreement,
                         ::testing::Values(SlackLaw::kHard, SlackLaw::kSmooth));

TEST(BackendAgreement, IlqgReachesTheSameOptimumThroughEither) {
  IlqgOptions tight;
  tight.cost_tolerance = 1e-12;
  tight.max_iterations = 500;
  for (const State& x0 : {kCase1, kCase2}) {
    for (ActuatorSet set : test::kAllSets) {
      const OptimalControlProblem problem = test::paper_problem(x0, set);
      AnalyticDynamics analytic = test::analytic_dynamics(SlackLaw::kSmooth, 0.02, DiscreteScheme::kMujocoEuler);
      MujocoDynamics mujoco(test::ankle_model(), test::kDt);
      mujoco.set_slack(SlackLaw::kSmooth, 0.02);
      const IlqgResult a = solve_ilqg(analytic, problem, test::zero_controls(), tight);
      const IlqgResult m = solve_ilqg(mujoco, problem, test::zero_controls(), tight);
      const double relative = std::abs(a.cost - m.cost) / a.cost;
      std::printf("%-16s analytic %.10e (%d it)  mujoco %.10e (%d it)  rel %.2e\n",
                  test::label(x0, set).c_str(), a.cost, a.iterations, m.cost, m.iterations, relative);
      EXPECT_TRUE(is_converged(a.termination)) << test::label(x0, set);
      EXPECT_TRUE(is_converged(m.termination)) << test::label(x0, set);
      EXPECT_LT(relative, 1e-4) << test::label(x0, set);
      // And the MuJoCo plan, replayed through the analytic model, costs what it claimed.
      const double replayed = problem.cost.total(rollout(analytic, x0, m.plan.controls), m.plan.controls);
      EXPECT_NEAR(replayed, m.cost, 1e-9 * m.cost) << test::label(x0, set);
    }
  }
}

TEST(MujocoBackend, LeavesTheCallersModelAloneAndUsesThePlanDt) {
  ModelPtr model = load_ankle_model(default_model_path());
  const double timestep = model->opt.timestep;
  std::vector<mjtByte> limited(model->actuator_ctrllimited, model->actuator_ctrllimited + model->nu);
  MujocoDynamics dynamics(model.get(), 0.005);
  EXPECT_EQ(dynamics.dt(), 0.005);
  EXPECT_EQ(model->opt.timestep, timestep);
  for (int k = 0; k < model->nu; ++k) EXPECT_EQ(model->actuator_ctrllimited[k], limited[k]);
  AnalyticDynamics analytic(test::nominal_parameters(), DiscreteScheme::kMujocoEuler, 0.005);
  const State x(0.3, -0.2, 0.4, 0.1, 0.2);
  const Control u(0.5, 0.2, -0.4);
  EXPECT_LT((dynamics.step(x, u) - analytic.step(x, u)).cwiseAbs().maxCoeff(), 1e-12);
}

// The MuJoCo back-end's reference plant (what plan_best polishes its mode schedules
// on) is the MJCF's own plant: on a model carrying the distinct parameters, at the
// plan's dt (not the MJCF's timestep), its analytic step is MuJoCo's step under the
// hard law through every branch (each string slack, the motor saturated both ways).
// It would catch the nominal parameters, the MJCF's timestep or the explicit Euler
// scheme taken instead.
TEST(MujocoBackend, ItsReferencePlantIsTheMjcfsPlantAtThePlanDt) {
  ModelPtr model = load_ankle_model(default_model_path());
  write_plant_parameters(test::distinct_parameters(), model.get());
  MujocoDynamics mujoco(model.get(), 0.004);
  mujoco.set_slack(SlackLaw::kHard, 0.0);
  const std::optional<ReferencePlant> plant = mujoco.reference_plant();
  ASSERT_TRUE(plant.has_value());
  EXPECT_EQ(plant->dt, 0.004);
  EXPECT_EQ(plant->scheme, DiscreteScheme::kMujocoEuler);
  EXPECT_EQ(plant->parameters.alpha, test::distinct_parameters().alpha);
  EXPECT_EQ(plant->parameters.Rp, test::distinct_parameters().Rp);
  AnalyticDynamics reference(plant->parameters, plant->scheme, plant->dt);
  reference.set_slack(SlackLaw::kHard, 0.0);
  const Control u(0.7, 0.2, -0.6);
  for (const State& x : test::branch_states()) {
    EXPECT_LT((mujoco.step(x, u) - reference.step(x, u)).cwiseAbs().maxCoeff(), 1e-12);
  }
  // The analytic back-end's reference plant is itself.
  const AnalyticDynamics analytic(test::distinct_parameters(), DiscreteScheme::kMujocoEuler, 0.004);
  const std::optional<ReferencePlant> own = analytic.reference_plant();
  ASSERT_TRUE(own.has_value());
  EXPECT_EQ(own->scheme, DiscreteScheme::kMujocoEuler);
  EXPECT_EQ(own->dt, 0.004);
  EXPECT_EQ(own->parameters.keps, test::distinct_parameters().keps);
}

// Under the hard law a MuJoCo-back-end plan is polished over mode schedules too (on its
// reference plant), and what it returns is still MuJoCo's: the plan's states are the
// MJCF's rollout of its controls and its cost is theirs. A short Case 2 pneumatic-only
// problem (0.4 s) with two starts keeps it to seconds.
TEST(MujocoBackend, PlansArePolishedOnTheReferencePlantAndStayMujocos) {
  OptimalControlProblem problem = test::paper_problem(kCase2, ActuatorSet::kPneumaticOnly);
  problem.horizon = 40;
  MujocoDynamics mujoco(test::ankle_model(), test::kDt);
  mujoco.set_slack(SlackLaw::kHard, 0.0);
  EscapeOptions options;
  options.random_starts = 0;
  options.co_contraction_levels.clear();
  options.cross_warm_starts = false;
  const PlanResult r = plan_best(mujoco, problem, SlackLaw::kHard, 0.0, options);
  const bool polished = std::any_of(r.starts.begin(), r.starts.end(), [](const StartReport& s) {
    return s.label.rfind("mode polish of ", 0) == 0;
  });
  EXPECT_TRUE(polished) << "no polish was run on the MuJoCo back-end";
  for (const StartReport& s : r.starts) EXPECT_LE(r.best.cost, s.cost) << s.label;
  MujocoDynamics fresh(test::ankle_model(), test::kDt);
  fresh.set_slack(SlackLaw::kHard, 0.0);
  const std::vector<State> replay = rollout(fresh, problem.x0, r.best.plan.controls);
  for (std::size_t k = 0; k < replay.size(); ++k) {
    ASSERT_LT((replay[k] - r.best.plan.states[k]).cwiseAbs().maxCoeff(), 1e-12) << "state " << k;
  }
  EXPECT_NEAR(problem.cost.total(replay, r.best.plan.controls), r.best.cost, 1e-12 * r.best.cost);
}

// The planning copy computes no display geometry (tendon paths, geom and site frames).
// Against MuJoCo on a copy prepared the same way but with its geometry intact, on the
// distinct plant and through every branch, a step, its finite differences and a
// clone's step are the same bits. It would catch geometry the dynamics read, or the
// copy's other preparations (dt, unclamped controls) lost.
TEST(MujocoBackend, DroppingTheDisplayGeometryChangesNoBitOfAStepOrItsDifferences) {
  ModelPtr model = load_ankle_model(default_model_path());
  write_plant_parameters(test::distinct_parameters(), model.get());
  ASSERT_GT(model->ntendon, 0) << "the asset has no tendons: the test checks nothing";
  MujocoDynamics planning(model.get(), 0.004);
  const std::unique_ptr<DynamicsModel> clone = planning.clone_model();
  ModelPtr intact(mj_copyModel(nullptr, model.get()));
  intact->opt.timestep = 0.004;
  intact->opt.disableflags |= mjDSBL_CONTACT;
  for (int k = 0; k < intact->nu; ++k) intact->actuator_ctrllimited[k] = 0;
  DataPtr d(mj_makeData(intact.get()));
  ASSERT_GE(mj_name2id(model.get(), mjOBJ_GEOM, "foot"), 0);
  const Control u(0.7, 1.2, -0.6);  // valve 2 outside its box: unclamped in both
  for (const State& x : test::branch_states()) {
    write_state(intact.get(), x, d.get());
    for (int k = 0; k < kControlDim; ++k) d->ctrl[k] = u[k];
    d->time = 0.0;
    Eigen::Matrix<double, kStateDim, kStateDim, Eigen::RowMajor> a;
    Eigen::Matrix<double, kStateDim, kControlDim, Eigen::RowMajor> b;
    mjd_transitionFD(intact.get(), d.get(), 1e-6, 1, a.data(), b.data(), nullptr, nullptr);
    mj_step(intact.get(), d.get());
    EXPECT_GT(d->ten_length[0], 0.0) << "the reference computed no tendon";
    const int foot = mj_name2id(model.get(), mjOBJ_GEOM, "foot");  // 0.67 from the axis, at any angle
    EXPECT_GT(mju_dist3(d->geom_xpos + 3 * foot, d->xpos + 3 * model->geom_bodyid[foot]), 0.5)
        << "the reference placed the foot in its body's frame";
    const State next = read_state(intact.get(), d.get());
    StateMatrix A;
    ControlMatrix B;
    planning.linearize(x, u, &A, &B);
    EXPECT_EQ(planning.step(x, u), next);
    EXPECT_EQ(clone->step(x, u), next);
    EXPECT_EQ(A, StateMatrix(a));
    EXPECT_EQ(B, ControlMatrix(b));
  }
}

TEST(MujocoBackend, ControlsOutsideTheBoxAreNotClamped) {
  // Finite differences at a bound must see both sides of it: vv = -0.1 must lower
  // the pressure exactly as the (unclamped) analytic model does.
  MujocoDynamics mujoco(test::ankle_model(), test::kDt);
  AnalyticDynamics analytic = test::analytic_dynamics(SlackLaw::kHard, 0.01, DiscreteScheme::kMujocoEuler);
  const State x(0.1, 0.0, 0.2, 0.2, 0.0);
  const Control outside(-0.1, 1.2, -1.3);
  EXPECT_LT((mujoco.step(x, outside) - analytic.step(x, outside)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(MujocoBackend, SlackLawAndClonesAreIndependent) {
  // Near string 1's switch the two laws differ: margin1 = L0 keps P1 - r theta is 0
  // at x (hard flag 1, smooth 0.5) and -0.005 at near (hard 0, smooth about 0.47).
  const State x(0.05, 0.0, 0.1, 0.3, 0.0);
  const State near(0.06, 0.0, 0.1, 0.3, 0.0);
  MujocoDynamics hard(test::ankle_model(), test::kDt);
  hard.set_slack(SlackLaw::kHard, 0.01);
  std::unique_ptr<DynamicsModel> smooth = hard.clone_model();
  smooth->set_slack(SlackLaw::kSmooth, 0.05);
  AnalyticDynamics hard_ref = test::analytic_dynamics(SlackLaw::kHard, 0.01, DiscreteScheme::kMujocoEuler);
  AnalyticDynamics smooth_ref = test::analytic_dynamics(SlackLaw::kSmooth, 0.05, DiscreteScheme::kMujocoEuler);
  const Control u(0.3, 0.1, 0.0);
  for (const State& s : {x, near}) {
    EXPECT_LT((hard.step(s, u) - hard_ref.step(s, u)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((smooth->step(s, u) - smooth_ref.step(s, u)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_GT((hard.step(s, u) - smooth->step(s, u)).cwiseAbs().maxCoeff(), 1e-6);
  }
}

}  // namespace
}  // namespace has
