// The studio's incremental stepper against the batch simulator it must agree with:
// stepped in lockstep, a trial is run_closed_loop's run, step for step and bit for bit,
// in all three run modes (MPC re-plans on a planner thread), and under MPC on a
// tracking task (the reference shifted alike); stepped in real time it
// never posts an MPC request while one is still unanswered; and the time bookkeeping
// of advance() (remainder carried, at most max_steps) holds.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <memory>

#include "app/planning.h"
#include "app/studio/live_simulation.h"
#include "app/studio/plan_request.h"
#include "studio_test_support.h"

namespace has::studio {
namespace {

struct Fixture {
  Scenario scenario = test::short_case(1);
  ModelPtr model = load_scenario_model(scenario);
  PlannerThread main_planner;
  std::shared_ptr<const PublishedPlan> plan;

  // tracking: a 2 Hz sine with the gait task's running weight, so that every MPC
  // re-plan's reference is shifted to its step (sim/control_law.h) in both steppers.
  explicit Fixture(RunMode mode, bool tracking = false) {
    if (tracking) {
      scenario.reference.kind = ReferenceKind::kSine;
      scenario.reference.amplitude = 0.2;
      scenario.reference.frequency_hz = 2.0;
      scenario.reference.offset = -0.5;
      scenario.Wx_run = State(200.0, 0.5, 0.0, 0.0, 0.0);
    }
    scenario.run.mode = mode;
    scenario.run.replan_every = 3;
    scenario.run.disturbance = {Disturbance::Kind::kImpulse, 0.55, 3.0, 0.05};
    const std::uint64_t id = main_planner.submit(make_plan_request(scenario, model.get(), PlannerOptions{}));
    plan = main_planner.wait_for(id, std::chrono::minutes(3));
  }

  TrialSetup setup() const { return trial_setup(scenario.run, model.get(), plan); }

  ClosedLoopResult reference() const {
    ClosedLoopSettings settings;
    settings.mode = scenario.run.mode;
    settings.duration_s = scenario.run.duration_s;
    settings.replan_every = scenario.run.replan_every;
    settings.disturbance = scenario.run.disturbance;
    const std::unique_ptr<DynamicsModel> planner = make_dynamics(scenario, model.get());
    return run_closed_loop(model.get(), plan->request.problem, plan->result.best.plan, *planner, settings);
  }
};

// A live simulation of the fixture's plan with its own MPC planner, the lines every
// test below opens with. start() is false when the fixture's plan did not arrive.
struct StartedTrial {
  Fixture f;
  PlannerThread mpc;
  LiveSimulation sim{&mpc};

  explicit StartedTrial(RunMode mode) : f(mode) {}
  // `adjust`, when given, edits the fixture's setup before the start.
  bool start(const std::function<void(TrialSetup*)>& adjust = nullptr) {
    if (!f.plan) return false;
    TrialSetup setup = f.setup();
    if (adjust) adjust(&setup);
    sim.start(setup);
    return true;
  }
};

// Runs the trial in lockstep to `steps`, blocking on the MPC planner as a headless
// driver does.
void run_lockstep(LiveSimulation& sim, PlannerThread& mpc, int steps) {
  while (sim.step_index() < steps) {
    sim.advance_lockstep(steps - sim.step_index());
    if (const auto id = sim.waiting_for()) {
      ASSERT_TRUE(mpc.wait_for(*id, std::chrono::minutes(1))) << "no answer";
    }
  }
}

void expect_lockstep_equals_closed_loop(const Fixture& f, RunMode mode) {
  ASSERT_TRUE(f.plan) << "the plan did not arrive";
  const ClosedLoopResult expected = f.reference();
  ASSERT_EQ(expected.steps.size(), 80u) << "0.8 s at dt 0.01, beyond the 0.5 s horizon";

  PlannerThread mpc;
  LiveSimulation sim(&mpc);
  sim.start(f.setup());
  run_lockstep(sim, mpc, static_cast<int>(expected.steps.size()));
  ASSERT_EQ(sim.history().size(), expected.steps.size());
  for (std::size_t k = 0; k < expected.steps.size(); ++k) {
    const ExecutedStep& a = sim.history()[k];
    const ExecutedStep& b = expected.steps[k];
    ASSERT_EQ(a.t, b.t) << k;
    for (int i = 0; i < kStateDim; ++i) ASSERT_EQ(a.x[i], b.x[i]) << "step " << k << " state " << i;
    for (int i = 0; i < kControlDim; ++i) ASSERT_EQ(a.u[i], b.u[i]) << "step " << k << " control " << i;
    ASSERT_EQ(a.disturbance, b.disturbance) << k;
  }
  for (int i = 0; i < kStateDim; ++i) EXPECT_EQ(sim.state()[i], expected.final_state[i]);
  if (mode == RunMode::kMpc) {
    EXPECT_EQ(sim.mpc_stats().replans, expected.replans);
    EXPECT_GT(sim.mpc_stats().replans, 20);
  }
}

class LockstepTrial : public ::testing::TestWithParam<RunMode> {};

TEST_P(LockstepTrial, EqualsRunClosedLoopStepForStep) {
  expect_lockstep_equals_closed_loop(Fixture(GetParam()), GetParam());
}

// Tracking under MPC: the studio's re-plans (on a planner thread, with its workspace)
// and run_closed_loop's (with its own) shift the reference alike, step for step.
TEST(LiveSimulation, TrackingMpcEqualsRunClosedLoopStepForStep) {
  const Fixture f(RunMode::kMpc, true);
  ASSERT_TRUE(f.plan);
  ASSERT_TRUE(f.plan->request.problem.tracks());
  expect_lockstep_equals_closed_loop(f, RunMode::kMpc);
}

INSTANTIATE_TEST_SUITE_P(Modes, LockstepTrial,
                         ::testing::Values(RunMode::kOpenLoop, RunMode::kFeedback, RunMode::kMpc),
                         [](const auto& info) { return std::string(to_string(info.param)); });

TEST(LiveSimulation, RealTimeMpcPostsOnlyWhenTheLastRequestIsAnswered) {
  StartedTrial t(RunMode::kMpc);
  ASSERT_TRUE(t.start([](TrialSetup* setup) { setup->replan_every = 1; }));
  LiveSimulation& sim = t.sim;
  for (int k = 0; k < 60; ++k) {
    ASSERT_EQ(sim.advance(sim.dt(), 1), 1);
    // At most one request is ever outstanding: a latest-wins planner would otherwise
    // cancel every solve before it could answer.
    EXPECT_LE(sim.mpc_stats().requests, sim.mpc_stats().replans + 1) << k;
  }
  EXPECT_GE(sim.mpc_stats().requests, 1);
  EXPECT_EQ(t.mpc.superseded_count(), 0u) << "a request was posted over an unanswered one";
}

TEST(LiveSimulation, AdvanceCarriesTheRemainderAndCapsTheSteps) {
  StartedTrial t(RunMode::kFeedback);
  ASSERT_TRUE(t.start());
  LiveSimulation& sim = t.sim;
  EXPECT_EQ(sim.advance(0.015, 100), 1);  // 1.5 steps: one now, half a step owed
  EXPECT_EQ(sim.advance(0.005, 100), 1);  // the owed half completes the second
  EXPECT_EQ(sim.step_index(), 2);
  EXPECT_EQ(sim.advance(10.0, 7), 7) << "a slow frame is capped";
  EXPECT_EQ(sim.advance(0.0, 100), 1) << "and owes at most one step afterwards";
  sim.restart();
  EXPECT_EQ(sim.step_index(), 0);
  EXPECT_TRUE(sim.history().empty());
  EXPECT_EQ(sim.state(), t.f.plan->request.problem.x0);
}

// A trial longer than the cap keeps the newest steps, contiguous and in order, and
// never more than kHistoryCap of them: unbounded growth, or trimming the newest end,
// fails here.
TEST(LiveSimulation, HistoryKeepsTheNewestStepsUpToItsCap) {
  StartedTrial t(RunMode::kFeedback);
  ASSERT_TRUE(t.start());
  LiveSimulation& sim = t.sim;
  const int steps = static_cast<int>(LiveSimulation::kHistoryCap + LiveSimulation::kHistoryCap / 3);
  std::size_t largest = 0;
  while (sim.step_index() < steps) {
    sim.advance_lockstep(std::min(1000, steps - sim.step_index()));
    largest = std::max(largest, sim.history().size());
  }
  EXPECT_LE(largest, LiveSimulation::kHistoryCap);
  const std::vector<ExecutedStep>& h = sim.history();
  ASSERT_FALSE(h.empty());
  EXPECT_EQ(h.back().t, (steps - 1) * sim.dt());
  EXPECT_EQ(h.size(), static_cast<std::size_t>(steps) - LiveSimulation::kHistoryCap / 2);
  for (std::size_t k = 1; k < h.size(); ++k) {
    ASSERT_NEAR(h[k].t - h[k - 1].t, sim.dt(), 1e-9) << "a gap at " << k;
  }
}

TEST(LiveSimulation, PushAddsTheTorqueForItsDuration) {
  StartedTrial t(RunMode::kOpenLoop);
  ASSERT_TRUE(t.start([](TrialSetup* setup) { setup->disturbance = {}; }));
  LiveSimulation& sim = t.sim;
  sim.advance_lockstep(5);
  sim.push(2.5, 0.03);
  sim.advance_lockstep(5);
  const auto& h = sim.history();
  for (int k = 0; k < 10; ++k) EXPECT_EQ(h[k].disturbance, k >= 5 && k < 8 ? 2.5 : 0.0) << k;
}

TEST(LiveSimulation, APerturbationMovesThePlant) {
  Fixture f(RunMode::kOpenLoop);
  ASSERT_TRUE(f.plan);
  PlannerThread mpc;
  LiveSimulation free_run(&mpc), pushed(&mpc);
  TrialSetup setup = f.setup();
  setup.disturbance = {};
  free_run.start(setup);
  pushed.start(setup);
  // A spring pulling the link's body sideways, as a Ctrl+right drag would.
  mjvPerturb pert;
  mjv_defaultPerturb(&pert);
  pert.select = mj_name2id(pushed.model(), mjOBJ_BODY, "link");
  ASSERT_GT(pert.select, 0);
  pert.active = mjPERT_TRANSLATE;
  const mjData* d = pushed.data();
  for (int i = 0; i < 3; ++i) pert.refpos[i] = d->xipos[3 * pert.select + i];
  pert.refpos[0] += 0.5;
  pert.scale = 1.0;
  pushed.set_perturbation(pert);
  free_run.advance_lockstep(20);
  pushed.advance_lockstep(20);
  EXPECT_GT(std::abs(pushed.state()[kTheta] - free_run.state()[kTheta]), 1e-3);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(pushed.history()[k].u, free_run.history()[k].u) << "open loop";
}

}  // namespace
}  // namespace has::studio
