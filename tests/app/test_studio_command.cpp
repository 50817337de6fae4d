// The hybrid-studio executable itself: `plan` writes its two files and exits 0, every
// bad input exits non-zero with one line on stderr naming the problem, and
// `reproduce` writes the paper's runs, tables and figures.
#include <gtest/gtest.h>

#include <cmath>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <set>

#include <nlohmann/json.hpp>

#include "app/plan_files.h"
#include "app/planning.h"
#include "scenario/scenario_json.h"
#include "test_support.h"

#ifndef HAS_APP_DATA_DIR
#error "HAS_APP_DATA_DIR must name tests/data"
#endif

namespace has {
namespace {

namespace fs = std::filesystem;
using test::kCsvHeader;
using test::lines_of;
using test::read_text;
using test::split;
using test::TempFolder;
using test::write_text;
using test::Exited;
using test::quoted;
using test::studio;
using test::png_size;

const std::string kDataDir = HAS_APP_DATA_DIR;

std::set<std::string> entries_of(const std::string& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.insert(entry.path().filename());
  return names;
}

std::string fixed1(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

// Sum of squares over the control columns of a trajectory.csv: {Um, Ua}.
std::pair<double, double> csv_totals(const std::string& csv) {
  const std::vector<std::string> lines = lines_of(csv);
  double Um = 0.0, Ua = 0.0;
  for (std::size_t k = 1; k + 1 < lines.size(); ++k) {
    const std::vector<std::string> f = split(lines[k], ',');
    if (f.size() != 13) return {-1.0, -1.0};
    const double vv1 = std::strtod(f[6].c_str(), nullptr);
    const double vv2 = std::strtod(f[7].c_str(), nullptr);
    const double vm = std::strtod(f[8].c_str(), nullptr);
    Um += vm * vm;
    Ua += vv1 * vv1 + vv2 * vv2;
  }
  return {Um, Ua};
}

// The CSV the executable should have written, planned here in-process.
std::string expected_csv(const std::string& scenario_path, bool single_start) {
  const Scenario s = load_scenario(scenario_path);
  const ModelPtr m = load_scenario_model(s);
  EscapeOptions escape;
  escape.enabled = !single_start;
  return plan_trajectory_csv(run_plan(s, m.get(), escape));
}

TEST(StudioPlan, ShortScenarioWritesSummaryAndTrajectoryAndExitsZero) {
  TempFolder tmp;
  const std::string scenario = kDataDir + "/short_plan.json";
  const std::string out = tmp / "plan_out";
  ASSERT_FALSE(fs::exists(out));
  const Exited run = studio("plan " + quoted(scenario) + " --out " + quoted(out), tmp);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_NE(run.out.find("wrote " + out), std::string::npos) << run.out;
  EXPECT_EQ(entries_of(out),
            (std::set<std::string>{"summary.json", "trajectory.csv", "spectra.csv"}));

  const std::string csv = read_text(out + "/trajectory.csv");
  const std::vector<std::string> lines = lines_of(csv);
  ASSERT_EQ(lines.size(), 1u + 50u + 1u) << "horizon_s 0.5 at dt 0.01";
  EXPECT_EQ(lines[0], kCsvHeader);
  EXPECT_EQ(csv, expected_csv(scenario, false)) << "not the plan of the scenario";

  const nlohmann::json summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  EXPECT_TRUE(same_scenario(parse_scenario(summary["settings"].dump(), "settings"),
                            load_scenario(scenario)));
  EXPECT_EQ(summary["settings"]["name"], "short case 1");
  EXPECT_EQ(summary["settings"]["horizon_s"], 0.5);
  const auto [Um, Ua] = csv_totals(csv);
  EXPECT_DOUBLE_EQ(summary["Um"].get<double>(), Um);
  EXPECT_DOUBLE_EQ(summary["Ua"].get<double>(), Ua);
  EXPECT_GT(summary["starts"].size(), 1u);
}

TEST(StudioPlan, SingleStartRunsOneSolveFromZero) {
  TempFolder tmp;
  const std::string scenario = kDataDir + "/short_plan.json";
  const std::string out = tmp / "plan_out";
  const Exited run =
      studio("plan " + quoted(scenario) + " --out " + quoted(out) + " --single-start", tmp);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  ASSERT_EQ(summary["starts"].size(), 1u) << summary["starts"];
  EXPECT_EQ(summary["starts"][0]["start"], "zero");
  EXPECT_EQ(summary["best_start"], "zero");
  EXPECT_EQ(read_text(out + "/trajectory.csv"), expected_csv(scenario, true));
}

// A budget far below one ILQG iteration (1 us; one iteration of this 50-step problem
// takes tens of us) ends the search at once: the plan written is still a whole, finite
// plan of the scenario (the best found in time), and the summary and the printed line
// say that the budget ended it. (At 1 ms, the former smallest budget, a start could
// converge in time on a fast moment: 26 iterations of the zero start took 0.8 ms.)
TEST(StudioPlan, AnExhaustedBudgetWritesTheBestPlanSoFarAndSaysSo) {
  TempFolder tmp;
  const std::string scenario = kDataDir + "/short_plan.json";
  const std::string out = tmp / "plan_out";
  const Exited run = studio("plan " + quoted(scenario) + " --out " + quoted(out) + " --budget 1e-6", tmp);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("the time budget ended the search"), std::string::npos) << run.out;
  const nlohmann::json summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  EXPECT_EQ(summary["budget_exhausted"], true);
  EXPECT_EQ(summary["converged"], false);
  ASSERT_TRUE(summary["cost"].is_number());
  EXPECT_TRUE(std::isfinite(summary["cost"].get<double>()));
  EXPECT_EQ(lines_of(read_text(out + "/trajectory.csv")).size(), 1u + 50u + 1u);
  const Exited refused = studio("plan " + quoted(scenario) + " --out " + quoted(out) + " --budget 0", tmp);
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.err.find("--budget"), std::string::npos) << refused.err;
}

TEST(StudioPlan, MujocoBackendPlans) {
  TempFolder tmp;
  const std::string scenario = kDataDir + "/short_mujoco.json";
  const std::string out = tmp / "mujoco_out";
  const Exited run = studio("plan " + quoted(scenario) + " --out " + quoted(out), tmp);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string csv = read_text(out + "/trajectory.csv");
  const std::vector<std::string> lines = lines_of(csv);
  ASSERT_EQ(lines.size(), 1u + 30u + 1u) << "horizon_s 0.3 at dt 0.01";
  EXPECT_EQ(lines[0], kCsvHeader);
  const nlohmann::json summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  EXPECT_EQ(summary["settings"]["backend"], "mujoco");
  EXPECT_EQ(summary["settings"]["scheme"], "mujoco") << "the default scheme of mujoco";
  ASSERT_EQ(summary["final_state"].size(), 5u);
  EXPECT_GT(summary["final_state"][0].get<double>(), -0.7 + 0.05) << "the ankle did not move";
  EXPECT_GT(summary["Um"].get<double>(), 1.0);
  const auto [Um, Ua] = csv_totals(csv);
  EXPECT_DOUBLE_EQ(summary["Um"].get<double>(), Um);
  EXPECT_DOUBLE_EQ(summary["Ua"].get<double>(), Ua);
}

struct BadScenario {
  const char* label;
  const char* json;
  std::vector<std::string> message_parts;  // each must appear on stderr
};

// Keeps ctest's names readable (gtest would print the bytes of the struct).
void PrintTo(const BadScenario& bad, std::ostream* os) { *os << bad.label; }

class StudioBadScenario : public ::testing::TestWithParam<BadScenario> {};

TEST_P(StudioBadScenario, ExitsNonZeroNamingTheFieldAndWritesNothing) {
  const BadScenario& bad = GetParam();
  TempFolder tmp;
  const std::string scenario = tmp / (std::string(bad.label) + ".json");
  write_text(scenario, bad.json);
  const std::string out = tmp / "out";
  const Exited run = studio("plan " + quoted(scenario) + " --out " + quoted(out), tmp);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.exit_code, -1) << "crashed";
  EXPECT_TRUE(run.err.starts_with("hybrid-studio: error: " + scenario + ": ")) << run.err;
  for (const std::string& part : bad.message_parts) {
    EXPECT_NE(run.err.find(part), std::string::npos) << "expected " << part << " in: " << run.err;
  }
  EXPECT_EQ(lines_of(run.err).size(), 1u) << run.err;
  EXPECT_FALSE(fs::exists(out)) << "a failed plan must not create its output folder";
}

INSTANTIATE_TEST_SUITE_P(
    Files, StudioBadScenario,
    ::testing::Values(
        BadScenario{"unknown_key", R"({"horizon_s": 0.5, "Wxx": [1, 1, 0, 0, 0]})",
                    {"unknown key \"Wxx\"", "known keys"}},
        BadScenario{"short_x0", R"({"horizon_s": 0.5, "x0": [-0.7, 0, 0, 0]})",
                    {"field \"x0\"", "5 numbers, got 4"}},
        BadScenario{"long_x0", R"({"horizon_s": 0.5, "x0": [-0.7, 0, 0, 0, 0, 0]})",
                    {"field \"x0\"", "5 numbers, got 6"}},
        BadScenario{"overflow", R"({"dt": 0.01, "horizon_s": 1e999})",
                    {"field \"horizon_s\"", "1e999", "too large"}},
        BadScenario{"negative_wx", R"({"horizon_s": 0.5, "Wx": [100, -20, 0, 0, 0]})",
                    {"field \"Wx\"", ">= 0", "-20"}},
        BadScenario{"negative_horizon", R"({"horizon_s": -0.5})",
                    {"field \"horizon_s\"", "[dt, 10]", "-0.5"}},
        BadScenario{"huge_angle", R"({"x0": [1e300, 0, 0, 0, 0]})",
                    {"field \"x0\"", "theta = 1e+300 rad is outside [-pi, pi]"}},
        BadScenario{"unknown_backend", R"({"horizon_s": 0.5, "backend": "bullet"})",
                    {"field \"backend\"", "\"bullet\"", "analytic", "mujoco"}},
        BadScenario{"malformed", R"({"horizon_s": 0.5, "dt": })", {"malformed JSON"}},
        BadScenario{"not_an_object", R"([0.5])", {"object"}}),
    [](const ::testing::TestParamInfo<BadScenario>& info) { return std::string(info.param.label); });

// The default MJCF with `from` replaced by `to` in every place, into tmp/name.
std::string model_variant(const TempFolder& tmp, const std::string& name, const std::string& from,
                          const std::string& to) {
  std::string xml = read_text(std::string(HAS_ASSET_DIR) + "/ankle.xml");
  const auto first = xml.find(from);
  EXPECT_NE(first, std::string::npos) << "the asset no longer contains " << from;
  for (auto at = first; at != std::string::npos; at = xml.find(from)) xml.replace(at, from.size(), to);
  write_text(tmp / name, xml);
  return tmp / name;
}

// alpha = 1e300 passes every parameter check (finite, positive), but the first
// rollout's forces overflow: the old plan_command wrote "cost": null and exited 0.
TEST(StudioPlan, ANonFinitePlanExitsNonZeroAndWritesNothing) {
  TempFolder tmp;
  const std::string model = model_variant(tmp, "strong.xml", "gainprm=\"100.0 ", "gainprm=\"1e300 ");
  write_text(tmp / "s.json", R"({"horizon_s": 0.3, "x0": [-0.7, 0, 0.5, 0, 0], "model": )" +
                                 nlohmann::json(model).dump() + "}");
  const std::string out = tmp / "out";
  const Exited run = studio("plan " + quoted(tmp / "s.json") + " --out " + quoted(out), tmp);
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_NE(run.err.find("no plan: the plan's cost is not finite"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(out + "/summary.json"));
  EXPECT_FALSE(fs::exists(out + "/trajectory.csv"));
}

// Lm = 1e-12 made the current's Euler step explode: "cost 0 (initial rollout not
// finite)" and exit 0. Now refused where dt and the model meet, before any solve.
TEST(StudioPlan, ADtTooCoarseForTheMotorsTimeConstantIsRefused) {
  TempFolder tmp;
  const std::string model = model_variant(tmp, "fast.xml", "dynprm=\"0.01 1.0 0.01\"", "dynprm=\"1e-12 1.0 0.01\"");
  write_text(tmp / "s.json", R"({"horizon_s": 0.3, "model": )" + nlohmann::json(model).dump() + "}");
  const std::string out = tmp / "out";
  const Exited run = studio("plan " + quoted(tmp / "s.json") + " --out " + quoted(out), tmp);
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_NE(run.err.find("field \"dt\": 0.01 s is not below 2 Lm/Rm = 2e-12 s"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("eq. (4) is unstable"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(out));
}

// The simulated plant's overrides meet dt too: Lm = 0.004 in "plant" is unstable at
// dt = 0.01 (2 Lm/Rm = 0.008 s) while the planner's model is fine.
TEST(StudioPlan, ASimulatedPlantTooFastForDtIsRefused) {
  TempFolder tmp;
  write_text(tmp / "s.json", R"({"horizon_s": 0.3, "plant": {"Lm": 0.004}})");
  const Exited run = studio("plan " + quoted(tmp / "s.json") + " --out " + quoted(tmp / "out"), tmp);
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_NE(run.err.find("not below 2 Lm/Rm = 0.008 s of the simulated plant"), std::string::npos) << run.err;
}

TEST(StudioPlan, AStartOutsideWhatTheActuatorsReachIsRefused) {
  TempFolder tmp;
  write_text(tmp / "p.json", R"({"x0": [0, 0, 1.5, 0, 0]})");
  Exited run = studio("plan " + quoted(tmp / "p.json") + " --out " + quoted(tmp / "out"), tmp);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("field \"x0\": pressure P1 = 1.5 is outside [0, 1]"), std::string::npos) << run.err;
  // (vc + vm) / Rm with vc = 0.01, vm in [-1, 1], Rm = 1: [-0.99, 1.01].
  write_text(tmp / "i.json", R"({"x_des": [0, 0, 0, 0, -1]})");
  run = studio("plan " + quoted(tmp / "i.json") + " --out " + quoted(tmp / "out"), tmp);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("field \"x_des\": current i = -1 is outside [-0.99, 1.01]"), std::string::npos) << run.err;
}

// The pair is replaced by swapping the folder, which would take anything else in it
// away: such a folder is refused before the solve, and kept as it was.
TEST(StudioPlan, AFolderHoldingOtherFilesIsRefusedAndKept) {
  TempFolder tmp;
  const std::string out = tmp / "out";
  fs::create_directories(out);
  write_text(out + "/notes.txt", "mine\n");
  const Exited run = studio("plan " + quoted(kDataDir + "/short_plan.json") + " --out " + quoted(out), tmp);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("it holds \"notes.txt\""), std::string::npos) << run.err;
  EXPECT_EQ(read_text(out + "/notes.txt"), "mine\n");
  EXPECT_FALSE(fs::exists(out + "/summary.json"));
}

TEST(StudioPlan, MissingScenarioFileExitsNonZeroNamingIt) {
  TempFolder tmp;
  const std::string scenario = tmp / "no_such_scenario.json";
  const std::string out = tmp / "out";
  const Exited run = studio("plan " + quoted(scenario) + " --out " + quoted(out), tmp);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.exit_code, -1) << "crashed";
  EXPECT_NE(run.err.find(scenario), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("cannot open"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(StudioPlan, OutputFolderUnderAFileExitsNonZeroNamingIt) {
  TempFolder tmp;
  const std::string file = tmp / "plain_file";
  write_text(file, "keep\n");
  const std::string out = file + "/out";
  const Exited run =
      studio("plan " + quoted(kDataDir + "/short_plan.json") + " --out " + quoted(out), tmp);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.exit_code, -1) << "crashed";
  EXPECT_NE(run.err.find("output folder " + out), std::string::npos) << run.err;
  EXPECT_EQ(read_text(file), "keep\n");
}

TEST(StudioPlan, OutputFolderInProcExitsNonZeroNamingIt) {
  TempFolder tmp;
  const std::string out = "/proc/has_app_test_no_such_folder/out";
  const Exited run =
      studio("plan " + quoted(kDataDir + "/short_plan.json") + " --out " + quoted(out), tmp);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.exit_code, -1) << "crashed";
  EXPECT_NE(run.err.find(out), std::string::npos) << run.err;
}

TEST(StudioPlan, OutputFolderThatIsAFileExitsNonZeroNamingIt) {
  TempFolder tmp;
  const std::string out = tmp / "taken";
  write_text(out, "keep\n");
  const Exited run =
      studio("plan " + quoted(kDataDir + "/short_plan.json") + " --out " + quoted(out), tmp);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find(out), std::string::npos) << run.err;
  EXPECT_EQ(read_text(out), "keep\n");
}

TEST(StudioArguments, MissingRequiredArgumentsExitNonZeroNamingThem) {
  TempFolder tmp;
  const std::string scenario = quoted(kDataDir + "/short_plan.json");
  const std::string out = tmp / "out";
  struct Case {
    std::string arguments, expected;
  };
  const Case cases[] = {{"plan " + scenario, "--out"},
                        {"plan --out " + quoted(out), "scenario"},
                        {"reproduce", "--out"},
                        {"", "subcommand"},
                        // CLI11 does not name an unknown subcommand, only that one is needed.
                        {"frobnicate --out " + quoted(out), "subcommand"}};
  for (const Case& c : cases) {
    const Exited run = studio(c.arguments, tmp);
    EXPECT_NE(run.exit_code, 0) << c.arguments;
    EXPECT_NE(run.exit_code, -1) << c.arguments << ": crashed";
    EXPECT_NE(run.err.find(c.expected), std::string::npos)
        << c.arguments << ": expected " << c.expected << " in: " << run.err;
  }
  EXPECT_FALSE(fs::exists(out));
}

// The lines of a markdown file that are table rows, split into trimmed cells.
std::vector<std::vector<std::string>> table_rows(const std::string& md) {
  std::vector<std::vector<std::string>> rows;
  for (const std::string& line : lines_of(md)) {
    if (!line.starts_with("|")) continue;
    std::vector<std::string> cells = split(line, '|');
    cells.erase(cells.begin());  // before the first '|'
    if (!cells.empty() && cells.back().empty()) cells.pop_back();
    for (std::string& c : cells) {
      while (!c.empty() && c.front() == ' ') c.erase(c.begin());
      while (!c.empty() && c.back() == ' ') c.pop_back();
    }
    rows.push_back(cells);
  }
  return rows;
}

TEST(StudioReproduce, WritesTheSixRunsTableThreeFiguresAndWeightOrders) {
  TempFolder tmp;
  const std::string out = tmp / "reproduce";
  const Exited run = studio("reproduce --out " + quoted(out), tmp);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("wrote " + out), std::string::npos) << run.out;

  // The six runs, each a plan of its case and actuator set.
  std::map<std::string, nlohmann::json> summary;
  for (const char* which : {"1", "2"}) {
    for (const char* set : {"motor", "pneumatic", "hybrid"}) {
      const std::string name = std::string("case") + which + "_" + set;
      const std::string folder = out + "/" + name;
      ASSERT_TRUE(fs::is_regular_file(folder + "/summary.json")) << folder;
      summary[name] = nlohmann::json::parse(read_text(folder + "/summary.json"));
      const nlohmann::json& settings = summary[name]["settings"];
      EXPECT_EQ(settings["name"], name);
      EXPECT_EQ(settings["actuators"], set);
      EXPECT_EQ(settings["x0"][0], which == std::string("1") ? -0.7 : -1.0);
      const std::string csv = read_text(folder + "/trajectory.csv");
      EXPECT_EQ(lines_of(csv).size(), 152u) << name;
      const auto [Um, Ua] = csv_totals(csv);
      EXPECT_DOUBLE_EQ(summary[name]["Um"].get<double>(), Um) << name;
      EXPECT_DOUBLE_EQ(summary[name]["Ua"].get<double>(), Ua) << name;
    }
  }

  // Table III: the paper's numbers beside the hybrid's, with one decimal.
  const std::string table3 = read_text(out + "/table3.md");
  const double um1 = summary["case1_hybrid"]["Um"], ua1 = summary["case1_hybrid"]["Ua"];
  const double um2 = summary["case2_hybrid"]["Um"], ua2 = summary["case2_hybrid"]["Ua"];
  const std::string row1 = "| Case 1 | 106.0 | " + fixed1(um1) + " | 32.3 | " + fixed1(ua1) + " |";
  const std::string row2 = "| Case 2 | 110.9 | " + fixed1(um2) + " | 64.8 | " + fixed1(ua2) + " |";
  EXPECT_NE(table3.find(row1 + "\n"), std::string::npos) << row1 << "\nin:\n" << table3;
  EXPECT_NE(table3.find(row2 + "\n"), std::string::npos) << row2 << "\nin:\n" << table3;
  for (const auto& [name, s] : summary) {
    const std::string totals =
        " | " + fixed1(s["Um"].get<double>()) + " | " + fixed1(s["Ua"].get<double>()) + " | ";
    const auto at = table3.find("| " + name + " | ");
    ASSERT_NE(at, std::string::npos) << name << " missing from table3.md";
    const std::string line = table3.substr(at, table3.find('\n', at) - at);
    EXPECT_NE(line.find(totals), std::string::npos) << totals << " not in: " << line;
  }

  // The paper's finding: from Case 2's harder start the hybrid uses more of the
  // pneumatic than from Case 1's.
  EXPECT_GT(ua2, ua1) << "Case 2's hybrid Ua should exceed Case 1's";

  // Fig. 3 and Fig. 4.
  EXPECT_EQ(png_size(out + "/fig3_phase_planes.png"), std::make_pair(1400L, 620L));
  EXPECT_EQ(png_size(out + "/fig4_time_courses.png"), std::make_pair(1400L, 1500L));
  // The hybrid runs' tracking figures: angle, torques and their spectra (docs/spectra.md).
  for (const char* which : {"1", "2"}) {
    EXPECT_EQ(png_size(out + "/spectra_case" + which + "_hybrid.png"), std::make_pair(1200L, 1300L));
    EXPECT_EQ(lines_of(read_text(out + "/case" + which + "_hybrid/spectra.csv")).size(), 77u)
        << "the header and 76 bins of 151 samples";
  }

  // Three candidate orders of the printed Wu, each one row after the paper's.
  const auto rows = table_rows(read_text(out + "/weight_orders.md"));
  std::vector<std::vector<std::string>> candidates;
  bool after_paper = false;
  for (const auto& r : rows) {
    if (after_paper) candidates.push_back(r);
    if (!r.empty() && r[0] == "paper") after_paper = true;
  }
  ASSERT_TRUE(after_paper) << "no paper row in weight_orders.md";
  ASSERT_EQ(candidates.size(), 3u);
  for (const auto& c : candidates) {
    ASSERT_EQ(c.size(), 6u) << "order, 4 totals, misfit";
    for (std::size_t k = 1; k < c.size(); ++k) {
      char* end = nullptr;
      std::strtod(c[k].c_str(), &end);
      EXPECT_TRUE(!c[k].empty() && *end == '\0') << c[0] << ": \"" << c[k] << "\"";
    }
  }
  // The default order is the one the six runs used, so its row repeats Table III.
  int defaults = 0;
  for (const auto& c : candidates) {
    if (c[0].find("default") == std::string::npos) continue;
    ++defaults;
    EXPECT_EQ(c[1], fixed1(um1));
    EXPECT_EQ(c[2], fixed1(ua1));
    EXPECT_EQ(c[3], fixed1(um2));
    EXPECT_EQ(c[4], fixed1(ua2));
  }
  EXPECT_EQ(defaults, 1);
  // The three are the three places the 1e-4 can take.
  const nlohmann::json record = nlohmann::json::parse(read_text(out + "/reproduce.json"));
  ASSERT_EQ(record["weight_orders"].size(), 3u);
  std::set<int> cheap;
  for (const auto& [label, entry] : record["weight_orders"].items()) {
    ASSERT_EQ(entry["Wu"].size(), 3u) << label;
    for (int k = 0; k < 3; ++k) {
      if (entry["Wu"][k].get<double>() == 1e-4) cheap.insert(k);
    }
  }
  EXPECT_EQ(cheap, (std::set<int>{0, 1, 2}));
}

}  // namespace
}  // namespace has
