// `hybrid-studio certify`: the executable writes summary.json and trajectory.csv for a
// short scenario, every number finite and consistent with the CSV, names the model
// it certified on, and refuses a bad scenario like `plan` does.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <set>

#include <nlohmann/json.hpp>

#include "scenario/scenario_json.h"
#include "test_support.h"

namespace has {
namespace {

namespace fs = std::filesystem;
using test::Exited;
using test::kCsvHeader;
using test::lines_of;
using test::quoted;
using test::read_text;
using test::split;
using test::studio;
using test::TempFolder;
using test::write_text;

const std::string kDataDir = HAS_APP_DATA_DIR;

bool finite_number(const nlohmann::json& j) { return j.is_number() && std::isfinite(j.get<double>()); }

// V = (x_des - x_N)' Wx (x_des - x_N) + dt sum u' Wu u from the CSV rows and the settings.
double csv_cost(const std::string& csv, const nlohmann::json& settings) {
  const std::vector<std::string> lines = lines_of(csv);
  const double dt = settings["dt"].get<double>();
  double running = 0.0;
  for (std::size_t k = 1; k + 1 < lines.size(); ++k) {
    const std::vector<std::string> f = split(lines[k], ',');
    for (int j = 0; j < 3; ++j) {
      const double u = std::strtod(f[6 + j].c_str(), nullptr);
      running += settings["Wu"][j].get<double>() * u * u;
    }
  }
  const std::vector<std::string> last = split(lines.back(), ',');
  double terminal = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double e = settings["x_des"][i].get<double>() - std::strtod(last[1 + i].c_str(), nullptr);
    terminal += settings["Wx"][i].get<double>() * e * e;
  }
  return terminal + dt * running;
}

TEST(StudioCertify, ShortScenarioWritesAConsistentSummaryAndTheBestTrajectory) {
  TempFolder tmp;
  const std::string scenario = kDataDir + "/short_plan.json";
  const std::string out = tmp / "certify_out";
  const Exited run = studio("certify " + quoted(scenario) + " --out " + quoted(out), tmp);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_NE(run.out.find("wrote " + out), std::string::npos) << run.out;
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(out)) names.insert(entry.path().filename());
  EXPECT_EQ(names, (std::set<std::string>{"summary.json", "trajectory.csv"}));

  const nlohmann::json s = nlohmann::json::parse(read_text(out + "/summary.json"));
  for (const char* field : {"best_cost", "ilqg_cost", "ilqg_reported_cost", "gap",
                            "max_constraint_violation", "certify_ms", "plan_ms"}) {
    EXPECT_TRUE(finite_number(s[field])) << field << " = " << s[field];
  }
  for (const char* field : {"primal_infeasibility", "dual_infeasibility", "complementarity",
                            "projected_gradient"}) {
    EXPECT_TRUE(finite_number(s["kkt"][field])) << field;
    EXPECT_GE(s["kkt"][field].get<double>(), 0.0) << field;
  }
  EXPECT_EQ(s["model"], "reference, euler scheme");
  EXPECT_DOUBLE_EQ(s["gap"].get<double>(),
                   s["ilqg_cost"].get<double>() / s["best_cost"].get<double>() - 1.0);
  ASSERT_GE(s["starts"].size(), 5u) << "ilqg, zero, straight line, co-contraction, random";
  EXPECT_EQ(s["starts"][0]["start"], "ilqg");
  bool best_listed = false;
  for (const nlohmann::json& start : s["starts"]) {
    EXPECT_TRUE(finite_number(start["cost"])) << start;
    EXPECT_TRUE(start["status"].is_string()) << start;
    EXPECT_GE(start["cost"].get<double>(), s["best_cost"].get<double>()) << start;
    best_listed |= start["start"] == s["best_start"];
  }
  EXPECT_TRUE(best_listed) << s["best_start"];
  EXPECT_TRUE(same_scenario(parse_scenario(s["settings"].dump(), "settings"), load_scenario(scenario)));

  const std::string csv = read_text(out + "/trajectory.csv");
  const std::vector<std::string> lines = lines_of(csv);
  ASSERT_EQ(lines.size(), 1u + 50u + 1u) << "horizon_s 0.5 at dt 0.01";
  EXPECT_EQ(lines[0], kCsvHeader);
  // The CSV holds the re-rolled best trajectory, every double exact: its cost is the
  // summary's best_cost up to the order of summation.
  EXPECT_NEAR(csv_cost(csv, s["settings"]), s["best_cost"].get<double>(),
              1e-12 * s["best_cost"].get<double>());
}

TEST(StudioCertify, MujocoBackendIsCertifiedOnTheReferenceModelWithTheMujocoScheme) {
  TempFolder tmp;
  const std::string out = tmp / "mujoco_out";
  const Exited run =
      studio("certify " + quoted(kDataDir + "/short_mujoco.json") + " --out " + quoted(out), tmp);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json s = nlohmann::json::parse(read_text(out + "/summary.json"));
  EXPECT_EQ(s["model"], "reference, mujoco scheme");
  // The plan's own cost (mj_step rollouts) and its re-roll on the reference model
  // with MuJoCo's scheme agree to the 4.5e-15 agreement of the two models, amplified
  // by a cost of order 10.
  EXPECT_NEAR(s["ilqg_cost"].get<double>(), s["ilqg_reported_cost"].get<double>(),
              1e-9 * s["ilqg_reported_cost"].get<double>());
  EXPECT_EQ(lines_of(read_text(out + "/trajectory.csv")).size(), 1u + 30u + 1u);
}

TEST(StudioCertify, BadScenarioExitsNonZeroNamingTheFieldAndWritesNothing) {
  TempFolder tmp;
  const std::string scenario = tmp / "bad.json";
  write_text(scenario, R"({"horizon_s": 0.5, "Wu": [0.1, 0.1]})");
  const std::string out = tmp / "out";
  const Exited run = studio("certify " + quoted(scenario) + " --out " + quoted(out), tmp);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.exit_code, -1) << "crashed";
  EXPECT_TRUE(run.err.starts_with("hybrid-studio: error: " + scenario + ": ")) << run.err;
  EXPECT_NE(run.err.find("field \"Wu\""), std::string::npos) << run.err;
  EXPECT_EQ(lines_of(run.err).size(), 1u) << run.err;
  EXPECT_FALSE(fs::exists(out)) << "a refused scenario must not create the output folder";
}

TEST(StudioCertify, MissingOutputArgumentExitsNonZeroNamingIt) {
  TempFolder tmp;
  const Exited run = studio("certify " + quoted(kDataDir + "/short_plan.json"), tmp);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("--out"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace has
