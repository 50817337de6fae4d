// app/tracking_study.h on a small subset (two frequencies, the three sets, short
// horizons): the files are whole and agree with the plans they report, and the
// numbers obey what holds by construction: the masks fix the single sets' motor
// shares, and the hybrid's search starts from each single set's best own start.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/planning.h"
#include "app/tracking_study.h"
#include "model/ankle_model.h"
#include "test_support.h"

namespace has {
namespace {

namespace fs = std::filesystem;
using test::lines_of;
using test::png_size;
using test::read_text;
using test::split;
using test::TempFolder;

// Two frequencies whose horizons (two periods: 1 s and 0.5 s) keep the test short.
TrackingStudyConfig small_study() {
  TrackingStudyConfig c = default_tracking_study();
  c.frequencies_hz = {2.0, 4.0};
  c.min_horizon_s = 0.0;
  return c;
}

class TrackingStudyTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new ModelPtr(load_scenario_model(paper_case(1)));
    std::ostringstream log;
    runs_ = new std::vector<TrackingStudyRun>(run_tracking_study(small_study(), model_->get(), log));
  }
  static void TearDownTestSuite() {
    delete runs_;
    delete model_;
  }
  static const TrackingStudyRun& run(double f, ActuatorSet set) {
    for (const TrackingStudyRun& r : *runs_)
      if (r.frequency_hz == f && r.set == set) return r;
    throw std::runtime_error("no run");
  }
  static ModelPtr* model_;
  static std::vector<TrackingStudyRun>* runs_;
};
ModelPtr* TrackingStudyTest::model_ = nullptr;
std::vector<TrackingStudyRun>* TrackingStudyTest::runs_ = nullptr;

// Every (frequency, set) planned once, on a horizon of at least the asked periods (a
// horizon rounded down would put the sine off its bin and bin 1 inside its octave).
TEST_F(TrackingStudyTest, PlansEveryFrequencyAndSetOverTheAskedPeriods) {
  ASSERT_EQ(runs_->size(), 6u);
  for (const TrackingStudyRun& r : *runs_) {
    EXPECT_GE(r.plan.scenario.horizon_s * r.frequency_hz, 2.0 - 1e-9) << r.name;
    EXPECT_LT(r.plan.scenario.horizon_s * r.frequency_hz - 2.0, r.frequency_hz * 0.01 + 1e-9) << r.name;
    EXPECT_EQ(r.plan.scenario.actuators, r.set);
    EXPECT_TRUE(std::isfinite(r.rms_theta) && r.rms_theta >= 0.0) << r.name;
    EXPECT_TRUE(std::isfinite(r.rms_theta_last_period) && r.rms_theta_last_period >= 0.0) << r.name;
  }
}

// Motor only: the valves are masked to 0, so from P = 0 the pressures stay 0 (eq. 1)
// and with the shipped gamma = 0 the muscle force is 0 (eq. 2): tau_a is exactly 0 and
// the motor's share exactly 1. Pneumatic only: vm is masked to 0 and the current starts
// at its rest vc / Rm, where eq. (4)'s step is exactly 0, so tau_m is one constant: no
// power in any bin but the mean's (rectangular), none in the sine's octave (Hann puts a
// constant in bins 0 and 1; two periods put bin 1 below f / sqrt 2). 1e-12 leaves room
// for the FFT's round-off (about 1e-30 of the power). Catches shares computed from the
// wrong columns, a band that takes in the mean, or a start that is not at rest.
TEST_F(TrackingStudyTest, TheMasksFixTheSingleSetsMotorShares) {
  ASSERT_EQ(read_plant_parameters(model_->get()).gamma, 0.0) << "the motor-only argument needs gamma = 0";
  for (double f : small_study().frequencies_hz) {
    const TrackingStudyRun& motor = run(f, ActuatorSet::kMotorOnly);
    ASSERT_TRUE(motor.motor_share_at_f && motor.motor_share_varying) << motor.name;
    EXPECT_NEAR(*motor.motor_share_at_f, 1.0, 1e-12) << motor.name;
    EXPECT_NEAR(*motor.motor_share_varying, 1.0, 1e-12) << motor.name;
    const TrackingStudyRun& pneumatic = run(f, ActuatorSet::kPneumaticOnly);
    ASSERT_TRUE(pneumatic.motor_share_at_f && pneumatic.motor_share_varying) << pneumatic.name;
    EXPECT_NEAR(*pneumatic.motor_share_at_f, 0.0, 1e-12) << pneumatic.name;
    EXPECT_NEAR(*pneumatic.motor_share_varying, 0.0, 1e-12) << pneumatic.name;
  }
}

// The hybrid's plan_best warm-starts ILQG from each single set's best own start (the
// same starts, solved the same way, as in that set's own run) and ILQG only accepts
// steps that lower the cost, so the hybrid costs no more than that start's plan; 1e-9
// relative is the round-off test_best_optimum allows for the same guarantee. (Not the
// RMS: the hybrid may trade tracking for effort. Not the single set's final plan: its
// own warm start from the hybrid may find more than the hybrid's search.) Catches a
// study that plans the sets with different problems or planners.
TEST_F(TrackingStudyTest, TheHybridCostsNoMoreThanEachSetsBestOwnStart) {
  for (double f : small_study().frequencies_hz) {
    const double hybrid = run(f, ActuatorSet::kHybrid).plan.result.best.cost;
    for (ActuatorSet set : {ActuatorSet::kMotorOnly, ActuatorSet::kPneumaticOnly}) {
      const TrackingStudyRun& single = run(f, set);
      ASSERT_TRUE(std::isfinite(single.own_starts_cost)) << single.name;
      EXPECT_GE(single.own_starts_cost, single.plan.result.best.cost) << single.name << ": the best is the least";
      EXPECT_LE(hybrid, single.own_starts_cost * (1.0 + 1e-9)) << single.name;
    }
  }
}

// The written study: a plan folder per run whose summary holds the RMS the table shows,
// the hybrid's tracking figure beside it, one table row per run, every run in the JSON,
// and the study's figure. Catches a table or JSON that reports other plans than the
// folders hold, and a missing or truncated figure.
TEST_F(TrackingStudyTest, WritesWholeFilesThatAgreeWithThePlans) {
  TempFolder tmp;
  const std::string out = tmp / "study";
  write_tracking_study(small_study(), *runs_, out);
  const nlohmann::json record = nlohmann::json::parse(read_text(out + "/tracking_study.json"));
  ASSERT_EQ(record["runs"].size(), runs_->size());
  const std::string md = read_text(out + "/tracking_study.md");
  for (const TrackingStudyRun& r : *runs_) {
    const std::string folder = out + "/" + r.name;
    const nlohmann::json summary = nlohmann::json::parse(read_text(folder + "/summary.json"));
    EXPECT_EQ(summary["tracking"]["rms_theta_rad"].get<double>(), r.rms_theta) << r.name;
    EXPECT_EQ(summary["cost"].get<double>(), r.plan.result.best.cost) << r.name;
    const std::size_t rows = lines_of(read_text(folder + "/trajectory.csv")).size();
    EXPECT_EQ(rows, static_cast<std::size_t>(r.plan.scenario.horizon_steps()) + 2) << r.name;
    if (r.set == ActuatorSet::kHybrid) {
      EXPECT_EQ(png_size(folder + "/tracking.png"), std::make_pair(1200L, 1300L)) << r.name;
    }
    char rms[32];
    std::snprintf(rms, sizeof rms, "%.4f", r.rms_theta);
    char f[32];
    std::snprintf(f, sizeof f, "%.3f", r.frequency_hz);
    const std::string row_start = std::string("| ") + f + " | ";
    bool found = false;
    for (const std::string& line : lines_of(md)) {
      if (!line.starts_with(row_start) || line.find(" | " + std::string(to_string(r.set)) + " | ") == std::string::npos)
        continue;
      found = true;
      EXPECT_EQ(split(line, '|')[4], std::string(" ") + rms + " ") << line;
    }
    EXPECT_TRUE(found) << r.name << " has no row in tracking_study.md";
  }
  EXPECT_EQ(png_size(out + "/tracking_study.png"), std::make_pair(1200L, 1000L));
}

}  // namespace
}  // namespace has

namespace has {
namespace {

// `reproduce --study NAME` knows one study; an unknown one, or one asked for beside
// --studies, is refused naming the option before any folder is made. Catches an
// unknown name falling through to the paper's runs.
TEST(TrackingStudyCommand, AnUnknownOrConflictingStudyIsRefusedNamingTheOption) {
  test::TempFolder tmp;
  const std::string out = tmp / "out";
  const test::Exited unknown = test::studio("reproduce --study nonsense --out " + test::quoted(out), tmp);
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.exit_code, -1) << "crashed";
  EXPECT_NE(unknown.err.find("--study: nonsense"), std::string::npos) << unknown.err;
  const test::Exited both = test::studio("reproduce --studies --study tracking --out " + test::quoted(out), tmp);
  EXPECT_NE(both.exit_code, 0);
  EXPECT_NE(both.err.find("--studies excludes --study"), std::string::npos) << both.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace has
