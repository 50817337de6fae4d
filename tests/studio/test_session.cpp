// The studio's session without a window: settings edits change the plan the way they
// should (the actuator mask zeroes the masked totals, a heavier weight lowers its
// actuator's use), run settings restart the trial without a re-plan, settings files
// round-trip exactly, and a bad settings file or MJCF leaves everything as it was with
// the error on show.
#include <gtest/gtest.h>

#include <filesystem>

#include "app/studio/session.h"
#include "app/studio/session_status.h"
#include "ankle/trajectory.h"
#include "scenario/scenario_json.h"
#include "studio_test_support.h"

namespace has::studio {
namespace {

using test::settle;
using test::short_case;
using test::TempFolder;
using test::write_text;

ControlTotals totals(const StudioSession& s) { return control_totals(s.plan()->result.best.plan.controls); }

TEST(Session, StartsWithAPlanAndATrial) {
  StudioSession s(short_case(1));
  ASSERT_TRUE(settle(s));
  ASSERT_TRUE(s.plan());
  EXPECT_TRUE(s.sim().started());
  EXPECT_EQ(s.sim().setup().plan, s.plan());
  EXPECT_EQ(s.plan()->request.problem.horizon, 50);
  EXPECT_EQ(s.plan()->request.problem.x0, short_case(1).x0);
}

TEST(Session, MaskingTheMotorMakesUmZero) {
  StudioSession s(short_case(2));
  ASSERT_TRUE(settle(s));
  const ControlTotals hybrid = totals(s);
  EXPECT_GT(hybrid.Um, 1.0);
  Scenario next = s.settings();
  next.actuators = ActuatorSet::kPneumaticOnly;
  ASSERT_TRUE(s.apply(next)) << s.error();
  ASSERT_TRUE(settle(s));
  EXPECT_EQ(s.plan()->request.problem.actuators, ActuatorSet::kPneumaticOnly);
  EXPECT_EQ(totals(s).Um, 0.0) << "the motor is masked: every vm is exactly zero";
  EXPECT_GT(totals(s).Ua, 0.0);
  next.actuators = ActuatorSet::kMotorOnly;
  ASSERT_TRUE(s.apply(next));
  ASSERT_TRUE(settle(s));
  EXPECT_EQ(totals(s).Ua, 0.0);
}

TEST(Session, AHeavierMotorWeightLowersUm) {
  StudioSession s(short_case(1));
  ASSERT_TRUE(settle(s));
  const ControlTotals before = totals(s);
  const double cost_before = s.plan()->result.best.cost;
  Scenario next = s.settings();
  next.Wu[kMotor] = 1.0;  // from 1e-4
  ASSERT_TRUE(s.apply(next));
  EXPECT_TRUE(s.plan_stale() || s.plan_pending());
  ASSERT_TRUE(settle(s));
  EXPECT_LT(totals(s).Um, before.Um);
  EXPECT_NE(s.plan()->result.best.cost, cost_before);
  ASSERT_NE(s.plan_settings(), nullptr);
  EXPECT_EQ(s.plan_settings()->Wu[kMotor], 1.0);
}

TEST(Session, ARunSettingRestartsTheTrialWithoutReplanning) {
  StudioSession s(short_case(1));
  ASSERT_TRUE(settle(s));
  const auto plan = s.plan();
  const std::uint64_t submitted = s.submitted_id();
  s.frame(0.2);
  EXPECT_GT(s.sim().step_index(), 0);
  Scenario next = s.settings();
  next.run.mode = RunMode::kOpenLoop;
  ASSERT_TRUE(s.apply(next));
  s.poll();
  EXPECT_EQ(s.submitted_id(), submitted) << "the plan does not depend on the run mode";
  EXPECT_EQ(s.plan(), plan);
  EXPECT_EQ(s.sim().step_index(), 0) << "the trial restarted";
  EXPECT_EQ(s.sim().setup().mode, RunMode::kOpenLoop);
}

TEST(Session, WithoutAutoReplanAChangeOnlyMarksThePlanStale) {
  StudioSession s(short_case(1));
  ASSERT_TRUE(settle(s));
  PlannerOptions o = s.planner_options();
  o.auto_replan = false;
  s.set_planner_options(o);
  const std::uint64_t submitted = s.submitted_id();
  Scenario next = s.settings();
  next.Wx[kTheta] = 50.0;
  ASSERT_TRUE(s.apply(next));
  s.poll();
  EXPECT_TRUE(s.plan_stale());
  EXPECT_EQ(s.submitted_id(), submitted);
  EXPECT_GT(s.replan(), submitted);
  EXPECT_FALSE(s.plan_stale());
  ASSERT_TRUE(settle(s));
  EXPECT_EQ(s.plan()->request.problem.cost.Wx[kTheta], 50.0);
}

TEST(Session, PausedFramesDoNotAdvance) {
  StudioSession s(short_case(1));
  ASSERT_TRUE(settle(s));
  s.paused = true;
  s.frame(0.5);
  EXPECT_EQ(s.sim().step_index(), 0);
  s.step_once();
  EXPECT_EQ(s.sim().step_index(), 1);
  s.paused = false;
  s.speed = 2.0;
  s.frame(0.1);
  EXPECT_EQ(s.sim().step_index(), 21) << "0.1 s of wall time at 2x";
}

// Settings with values that do not print short, overrides and a disturbance.
Scenario unusual_settings() {
  Scenario s = short_case(2);
  s.name = "round trip";
  s.x0 << -0.1 - 0.2, 1.0 / 3.0, 0.125, 0.0, -1e-7;
  s.x_des << 0.05, -0.0, 0.0, 0.0, 0.0;
  s.Wu = Control(0.1, 0.1 / 3.0, 1e-4 / 7.0);
  s.Wx[kOmega] = 20.000000000000004;
  s.actuators = ActuatorSet::kMotorOnly;
  s.slack = SlackLaw::kSmooth;
  s.run.mode = RunMode::kMpc;
  s.run.replan_every = 4;
  s.run.disturbance = {Disturbance::Kind::kStep, 0.3, -1.25, 0.01};
  s.run.plant = {{"alpha", 87.5}, {"ki", 2.0 + 1e-12}};
  return s;
}

TEST(Session, SettingsSavedAndLoadedRoundTripExactly) {
  TempFolder tmp;
  const std::string path = tmp / "settings.json";
  StudioSession a(short_case(1));
  ASSERT_TRUE(a.apply(unusual_settings())) << a.error();
  ASSERT_TRUE(a.save_settings(path)) << a.error();
  EXPECT_TRUE(same_scenario(load_scenario(path), unusual_settings()));

  StudioSession b(short_case(1));
  ASSERT_TRUE(b.load_settings(path)) << b.error();
  EXPECT_TRUE(same_scenario(b.settings(), unusual_settings()));
  EXPECT_EQ(b.message(), "loaded settings " + path);
  // And once more, from what b saves.
  const std::string again = tmp / "again.json";
  ASSERT_TRUE(b.save_settings(again));
  EXPECT_EQ(test::read_text(again), test::read_text(path));
}

// What must not change when a file is refused.
struct Snapshot {
  Scenario settings;
  const mjModel* model;
  int model_generation, plant_generation;
  std::uint64_t submitted;
  std::shared_ptr<const PublishedPlan> plan;
  explicit Snapshot(const StudioSession& s)
      : settings(s.settings()), model(s.model()), model_generation(s.model_generation()),
        plant_generation(s.plant_generation()), submitted(s.submitted_id()), plan(s.plan()) {}
  void expect_same(StudioSession& s) const {
    s.poll();
    EXPECT_TRUE(same_scenario(s.settings(), settings));
    EXPECT_EQ(s.model(), model);
    EXPECT_EQ(s.model_generation(), model_generation);
    EXPECT_EQ(s.plant_generation(), plant_generation);
    EXPECT_EQ(s.submitted_id(), submitted) << "nothing was re-planned";
    EXPECT_EQ(s.plan(), plan);
  }
};

TEST(Session, AMalformedSettingsFileLeavesTheSessionAsItWasAndShowsWhy) {
  TempFolder tmp;
  StudioSession s(short_case(1));
  ASSERT_TRUE(settle(s));
  const Snapshot before(s);
  const struct {
    const char* name;
    const char* text;
    const char* expected;
  } files[] = {{"malformed.json", R"({"horizon_s": 0.5, "dt": })", "malformed JSON"},
               {"negative.json", R"({"Wx": [100, -20, 0, 0, 0]})", "field \"Wx\""},
               {"unknown.json", R"({"Wxx": [1, 1, 0, 0, 0]})", "unknown key \"Wxx\""},
               {"bad_plant.json", R"({"plant": {"alpha": -1, "frobnicate": 2}})", "field \"plant\""}};
  for (const auto& f : files) {
    const std::string path = tmp / f.name;
    write_text(path, f.text);
    s.clear_error();
    EXPECT_FALSE(s.load_settings(path)) << f.name;
    EXPECT_NE(s.error().find(path), std::string::npos) << s.error();
    EXPECT_NE(s.error().find(f.expected), std::string::npos) << s.error();
    before.expect_same(s);
  }
  s.clear_error();
  EXPECT_FALSE(s.load_settings(tmp / "missing.json"));
  EXPECT_NE(s.error().find("cannot open"), std::string::npos) << s.error();
  before.expect_same(s);
  // The status dump carries the error, as the panel shows it.
  EXPECT_EQ(session_status(s)["error"], s.error());
}

TEST(Session, ABadMjcfLeavesTheModelAndShowsWhy) {
  TempFolder tmp;
  StudioSession s(short_case(1));
  ASSERT_TRUE(settle(s));
  const Snapshot before(s);
  const std::string broken = tmp / "broken.xml", other = tmp / "not_an_ankle.xml";
  write_text(broken, "<mujoco><worldbody><body></mujoco>");
  write_text(other, "<mujoco><worldbody><body><joint type=\"slide\"/><geom size=\"0.1\"/></body></worldbody></mujoco>");
  for (const std::string& path : {broken, other, tmp / "missing.xml"}) {
    s.clear_error();
    EXPECT_FALSE(s.open_model(path));
    EXPECT_NE(s.error().find(path), std::string::npos) << s.error();
    EXPECT_NE(s.error().find("the current one stays"), std::string::npos) << s.error();
    before.expect_same(s);
  }
  // A settings file naming a bad model is refused whole.
  const std::string settings = tmp / "names_broken.json";
  write_text(settings, "{\"model\": \"" + broken + "\"}");
  EXPECT_FALSE(s.load_settings(settings));
  EXPECT_NE(s.error().find(broken), std::string::npos) << s.error();
  before.expect_same(s);
}

TEST(Session, AnotherMjcfIsLoadedAndPlanned) {
  TempFolder tmp;
  const std::string copy = tmp / "ankle_copy.xml";
  std::filesystem::copy_file(default_model_path(), copy);
  StudioSession s(short_case(1));
  ASSERT_TRUE(settle(s));
  const int generation = s.model_generation();
  ASSERT_TRUE(s.open_model(copy)) << s.error();
  EXPECT_EQ(s.model_generation(), generation + 1);
  EXPECT_EQ(s.settings().model, copy);
  EXPECT_EQ(s.model_path(), copy);
  ASSERT_TRUE(settle(s));
  EXPECT_EQ(s.plan_settings()->model, copy);
}

TEST(Session, PlantOverridesReachTheSimulatedPlantAndOptionallyThePlanner) {
  StudioSession s(short_case(1));
  ASSERT_TRUE(settle(s));
  const std::uint64_t submitted = s.submitted_id();
  Scenario next = s.settings();
  next.run.plant = {{"ki", 1.0}};
  ASSERT_TRUE(s.apply(next));
  s.poll();
  EXPECT_EQ(read_plant_parameters(s.plant_model()).ki, 1.0);
  EXPECT_EQ(read_plant_parameters(s.model()).ki, 2.0);
  EXPECT_EQ(s.submitted_id(), submitted) << "a mismatch the planner does not know about";
  EXPECT_EQ(read_plant_parameters(s.sim().model()).ki, 1.0);
  PlannerOptions o = s.planner_options();
  o.plan_with_plant = true;
  s.set_planner_options(o);
  s.poll();
  EXPECT_GT(s.submitted_id(), submitted) << "now the planner plans with ki = 1";
}

TEST(Session, TheComparisonPlansAllThreeSets) {
  StudioSession s(short_case(2));
  ASSERT_TRUE(settle(s));
  s.compare();
  ASSERT_TRUE(settle(s, true));
  for (int i = 0; i < 3; ++i) {
    const auto p = s.comparison().plan(i);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->request.problem.actuators, Comparison::kSets[i]);
    EXPECT_EQ(p->request.problem.x0, short_case(2).x0);
  }
  const ControlTotals motor = control_totals(s.comparison().plan(0)->result.best.plan.controls);
  const ControlTotals pneumatic = control_totals(s.comparison().plan(1)->result.best.plan.controls);
  EXPECT_EQ(motor.Ua, 0.0);
  EXPECT_EQ(pneumatic.Um, 0.0);
  // A planning change makes them stale: they are dropped.
  Scenario next = s.settings();
  next.x0[kTheta] = -0.9;
  ASSERT_TRUE(s.apply(next));
  EXPECT_FALSE(s.comparison().requested());
}

TEST(Session, AnInvalidEditIsRefused) {
  StudioSession s(short_case(1));
  ASSERT_TRUE(settle(s));
  const Snapshot before(s);
  Scenario next = s.settings();
  next.horizon_s = 0.505;  // not a whole number of steps
  EXPECT_FALSE(s.apply(next));
  EXPECT_NE(s.error().find("horizon_s"), std::string::npos) << s.error();
  before.expect_same(s);
}

}  // namespace
}  // namespace has::studio

namespace has::studio {
namespace {

// Issue 10, item 8: the three-set overlay was dropped at every re-plan. While it is on,
// a change of the task clears it and plans it again, for the new task.
TEST(Session, TheThreeSetOverlayIsPlannedAgainAfterAChangeWhileOn) {
  StudioSession s(test::short_case(1));
  s.set_overlay_sets(true);
  ASSERT_TRUE(test::settle(s, true));
  const std::shared_ptr<const PublishedPlan> before = s.comparison().plan(0);
  ASSERT_TRUE(before);
  Scenario next = s.settings();
  next.Wx[kTheta] = 37.0;  // distinct from the paper's 100
  ASSERT_TRUE(s.apply(next));
  s.poll();
  EXPECT_TRUE(s.comparison().requested()) << "re-posted at once, not dropped";
  ASSERT_TRUE(test::settle(s, true));
  for (int i = 0; i < 3; ++i) {
    const auto p = s.comparison().plan(i);
    ASSERT_TRUE(p) << i;
    EXPECT_EQ(p->request.problem.cost.Wx[kTheta], 37.0) << "set " << i << " was planned for the new weights";
  }
  EXPECT_GT(s.comparison().plan(0)->request_id, before->request_id);
  s.set_overlay_sets(false);
  EXPECT_FALSE(s.comparison().requested());
  ASSERT_TRUE(s.apply(s.settings()));
  s.poll();
  EXPECT_FALSE(s.comparison().requested()) << "off stays off";
}

// Issue 10, item 2: while a value is dragged (changes closer than kPlanRest apart) each
// change gets a quick single-start preview instead of cancelling the full search over
// and over; once the value rests, the full search runs and the plan is pending until
// it is done.
TEST(Session, ADraggedValueGetsPreviewsThenTheFullSearchOnceItRests) {
  StudioSession s(short_case(1));
  ASSERT_TRUE(settle(s));
  Scenario next = s.settings();
  next.Wx[kTheta] = 61.0;
  ASSERT_TRUE(s.apply(next));
  s.poll();  // the first change after a rest: the full search at once
  next.Wx[kTheta] = 62.0;
  ASSERT_TRUE(s.apply(next));  // well within kPlanRest of the first
  s.poll();
  EXPECT_TRUE(s.plan_pending());
  // The preview answers with one start, for the newest value.
  std::shared_ptr<const PublishedPlan> preview;
  for (int k = 0; k < 2000 && !preview; ++k) {
    s.wait_for_planners(std::chrono::milliseconds(5));
    const auto p = s.plan();
    if (p && p->request.problem.cost.Wx[kTheta] == 62.0) preview = p;
    if (!preview) s.poll();
  }
  ASSERT_TRUE(preview);
  EXPECT_FALSE(preview->request.escape.enabled) << "the first answer to the dragged value is the preview";
  EXPECT_EQ(preview->result.starts.size(), 1u);
  EXPECT_TRUE(s.plan_pending()) << "the full search is still due";
  ASSERT_TRUE(settle(s));
  EXPECT_EQ(s.plan()->request.problem.cost.Wx[kTheta], 62.0);
  EXPECT_TRUE(s.plan()->request.escape.enabled) << "the full search followed the preview";
  EXPECT_GT(s.plan()->result.starts.size(), 1u);
}

}  // namespace
}  // namespace has::studio
