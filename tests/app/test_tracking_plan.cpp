// `hybrid-studio plan` on a tracking scenario (tests/data/short_tracking.json: a sine
// with a running weight): the cost includes the running term, summary.json reports the
// RMS tracking error, and that error is the one trajectory.csv shows against the sine.
// `certify` refuses such a scenario, naming the field, and writes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "scenario/scenario_json.h"
#include "test_support.h"

namespace has {
namespace {

namespace fs = std::filesystem;
using test::Exited;
using test::lines_of;
using test::quoted;
using test::read_text;
using test::split;
using test::studio;
using test::TempFolder;

const std::string kScenario = std::string(HAS_APP_DATA_DIR) + "/short_tracking.json";

nlohmann::json plan_summary(const std::string& scenario, const TempFolder& tmp, const std::string& name,
                            std::string* csv = nullptr) {
  const std::string out = tmp / name;
  const Exited run = studio("plan " + quoted(scenario) + " --out " + quoted(out) + " --single-start", tmp);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  if (csv) *csv = read_text(out + "/trajectory.csv");
  return nlohmann::json::parse(read_text(out + "/summary.json"));
}

TEST(TrackingPlan, SummaryHoldsTheRmsErrorOfTheWrittenTrajectory) {
  TempFolder tmp;
  std::string csv;
  const nlohmann::json summary = plan_summary(kScenario, tmp, "plan_out", &csv);
  ASSERT_TRUE(summary.contains("tracking")) << summary.dump(2);
  const nlohmann::json& tracking = summary["tracking"];
  EXPECT_EQ(tracking["reference"], "sine");

  // theta_r = 0.05 + 0.3 sin(2 pi 1.2 t) at every row of the CSV (t, theta columns 0, 1).
  double sum = 0.0;
  int rows = 0;
  for (const std::string& line : lines_of(csv)) {
    if (line.empty() || line[0] == 't') continue;
    const std::vector<std::string> cells = split(line, ',');
    const double t = std::stod(cells[0]), theta = std::stod(cells[1]);
    const double r = 0.05 + 0.3 * std::sin(2.0 * std::numbers::pi * 1.2 * t);
    sum += (theta - r) * (theta - r);
    ++rows;
  }
  ASSERT_EQ(rows, 51);
  // The CSV's numbers read back bit for bit (tests/app/test_plan_files.cpp), so the
  // two RMS agree to round-off of the sum.
  EXPECT_NEAR(tracking["rms_theta_rad"].get<double>(), std::sqrt(sum / rows), 1e-12);
  // The cost is the terminal, control and running state terms together.
  EXPECT_NEAR(summary["cost"].get<double>(),
              summary["terminal_cost"].get<double>() + summary["control_cost"].get<double>() +
                  tracking["running_state_cost"].get<double>(),
              1e-12 * summary["cost"].get<double>());
  EXPECT_GT(tracking["running_state_cost"].get<double>(), 0.0);
}

// The same sine with Wx_run = 0 asks only for the reference's end state: the plan with
// the running term must follow the sine more closely on the way. (Not by a fixed
// factor: at 0.3 rad and 1.2 Hz from rest the motor and the valves saturate, so no
// plan follows it closely; the test is that the running term acts.)
TEST(TrackingPlan, TheRunningTermLowersTheTrackingError) {
  TempFolder tmp;
  nlohmann::json plain = nlohmann::json::parse(read_text(kScenario));
  plain["Wx_run"] = {0, 0, 0, 0, 0};
  test::write_text(tmp / "plain.json", plain.dump());
  const double tracked = plan_summary(kScenario, tmp, "tracked")["tracking"]["rms_theta_rad"].get<double>();
  const nlohmann::json untracked = plan_summary(tmp / "plain.json", tmp, "plain");
  EXPECT_EQ(untracked["tracking"]["running_state_cost"].get<double>(), 0.0);
  EXPECT_LT(tracked, untracked["tracking"]["rms_theta_rad"].get<double>());
}

TEST(TrackingPlan, APointToPointPlanHasNoTrackingBlock) {
  TempFolder tmp;
  EXPECT_FALSE(plan_summary(std::string(HAS_APP_DATA_DIR) + "/short_plan.json", tmp, "p2p").contains("tracking"));
}

TEST(TrackingPlan, CertifyRefusesATrackingScenarioNamingTheField) {
  TempFolder tmp;
  const std::string out = tmp / "certify_out";
  const Exited run = studio("certify " + quoted(kScenario) + " --out " + quoted(out), tmp);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("field \"reference\""), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace has
