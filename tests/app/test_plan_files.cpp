// app/plan_files.h: the trajectory.csv and summary.json of a plan, read back and
// compared with the plan they were written from, number by number, bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include <nlohmann/json.hpp>

#include "app/output_files.h"
#include "analysis/crossover.h"
#include "app/plan_files.h"
#include "app/planning.h"
#include "model/reference_dynamics.h"
#include "scenario/scenario_json.h"
#include "test_support.h"

namespace has {
namespace {

namespace fs = std::filesystem;
using test::kCsvHeader;
using test::lines_of;
using test::split;

constexpr int kColumns = 13;
constexpr int kFirstControlColumn = 6;  // vv1, vv2, vm are columns 6, 7, 8 (from 0)
constexpr int kLastControlColumn = 8;

// Case 1 of the paper (150 steps), with awkward doubles and text in fields that do
// not change the plan (x_des where Wx is 0), so the settings round trip is tested
// on more than round numbers.
Scenario awkward_case1() {
  Scenario s = paper_case(1);
  s.name = "case 1, \"quoted\" \xc3\xa9";
  s.x_des[kP1] = 0.1 + 0.2;
  s.x_des[kP2] = std::numeric_limits<double>::denorm_min();
  s.x_des[kCurrent] = -1.0 / 3.0;
  return s;
}

struct Planned {
  ModelPtr model;
  PlanOutcome outcome;
  std::string csv;
  std::string summary;
};

// The files' contract holds for any plan of several starts, so the search is the
// default's without its most expensive parts (the single sets' whole plans and the
// mode polishes: most of a minute under ASan). Planned once per process; the suites
// of this file run in one process (tests/app/CMakeLists.txt).
EscapeOptions several_starts_without_polish() {
  EscapeOptions e;
  e.cross_warm_starts = false;
  e.polished_starts = 0;
  e.polished_smooth_stages = 0;
  return e;
}

const Planned& planned() {
  static const Planned p = [] {
    Planned q;
    const Scenario s = awkward_case1();
    q.model = load_scenario_model(s);
    q.outcome = run_plan(s, q.model.get(), several_starts_without_polish());
    q.csv = plan_trajectory_csv(q.outcome);
    q.summary = plan_summary_json(q.outcome);
    return q;
  }();
  return p;
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// The whole field as one double.
::testing::AssertionResult parse_number(const std::string& field, double* value) {
  char* end = nullptr;
  *value = std::strtod(field.c_str(), &end);
  if (field.empty() || end != field.c_str() + field.size()) {
    return ::testing::AssertionFailure() << "\"" << field << "\" is not one number";
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult field_is(const std::string& field, double expected) {
  double value = 0.0;
  if (auto parsed = parse_number(field, &value); !parsed) return parsed;
  if (!same_bits(value, expected)) {
    return ::testing::AssertionFailure() << "\"" << field << "\" reads back as " << std::hexfloat
                                         << value << ", the plan has " << expected << " ("
                                         << format_double(expected) << ")";
  }
  return ::testing::AssertionSuccess();
}

// The CSV's data rows, each split into its fields.
std::vector<std::vector<std::string>> csv_rows(const std::string& csv) {
  std::vector<std::string> lines = lines_of(csv);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 1; k < lines.size(); ++k) rows.push_back(split(lines[k], ','));
  return rows;
}

TEST(PlanTrajectoryCsv, HeaderThenOneRowPerStepAndTheFinalStateWithEmptyControls) {
  const Planned& p = planned();
  ASSERT_EQ(p.outcome.result.best.plan.horizon(), 150);
  ASSERT_FALSE(p.csv.empty());
  EXPECT_EQ(p.csv.back(), '\n');
  const std::vector<std::string> lines = lines_of(p.csv);
  ASSERT_EQ(lines.size(), 1u + 150u + 1u);
  EXPECT_EQ(lines[0], kCsvHeader);
  const auto rows = csv_rows(p.csv);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), static_cast<std::size_t>(kColumns)) << "row " << k << ": " << lines[k + 1];
    const bool last = k == 150;
    for (int c = 0; c < kColumns; ++c) {
      const bool control = c >= kFirstControlColumn && c <= kLastControlColumn;
      EXPECT_EQ(rows[k][c].empty(), last && control)
          << "row " << k << " column " << c << ": \"" << rows[k][c] << "\"";
    }
  }
}

TEST(PlanTrajectoryCsv, EveryNumberReadsBackAsTheBitIdenticalDoubleOfThePlan) {
  const Planned& p = planned();
  const Trajectory& plan = p.outcome.result.best.plan;
  const double dt = p.outcome.scenario.dt;
  const auto rows = csv_rows(p.csv);
  ASSERT_EQ(rows.size(), 151u);
  int nonzero_controls = 0;
  for (int k = 0; k <= 150; ++k) {
    const auto& row = rows[k];
    ASSERT_EQ(row.size(), static_cast<std::size_t>(kColumns));
    EXPECT_TRUE(field_is(row[0], k * dt)) << "t, row " << k;
    for (int j = 0; j < kStateDim; ++j) {
      EXPECT_TRUE(field_is(row[1 + j], plan.states[k][j])) << "state " << j << ", row " << k;
    }
    if (k == 150) continue;
    for (int j = 0; j < kControlDim; ++j) {
      EXPECT_TRUE(field_is(row[kFirstControlColumn + j], plan.controls[k][j]))
          << "control " << j << ", row " << k;
      if (plan.controls[k][j] != 0.0) ++nonzero_controls;
    }
  }
  EXPECT_GT(nonzero_controls, 50) << "the plan does nothing: a weak test";
}

TEST(PlanTrajectoryCsv, TorquesAndFlagsAreThoseOfTheRowsState) {
  const Planned& p = planned();
  // The plant the planner used, derived afresh from the model and the scenario.
  const PlantParameters params = planning_parameters(p.outcome.scenario, p.model.get());
  const auto rows = csv_rows(p.csv);
  ASSERT_EQ(rows.size(), 151u);
  int motor_torque_rows = 0;
  for (int k = 0; k <= 150; ++k) {
    const auto& row = rows[k];
    ASSERT_EQ(row.size(), static_cast<std::size_t>(kColumns));
    State x;
    for (int j = 0; j < kStateDim; ++j) ASSERT_TRUE(parse_number(row[1 + j], &x[j]));
    const JointTorques t = joint_torques(params, x);
    EXPECT_TRUE(field_is(row[9], t.tau_a)) << "tau_a, row " << k;
    EXPECT_TRUE(field_is(row[10], t.tau_m)) << "tau_m, row " << k;
    EXPECT_TRUE(field_is(row[11], t.h1)) << "h1, row " << k;
    EXPECT_TRUE(field_is(row[12], t.h2)) << "h2, row " << k;
    if (t.tau_m != 0.0) ++motor_torque_rows;
  }
  EXPECT_GT(motor_torque_rows, 50);
}

TEST(PlanSummaryJson, HoldsTheResultOfThePlan) {
  const Planned& p = planned();
  const PlanResult& result = p.outcome.result;
  const IlqgResult& best = result.best;
  const nlohmann::json j = nlohmann::json::parse(p.summary);
  for (const char* key : {"cost", "iterations", "converged", "solve_ms", "Um", "Ua",
                          "final_state", "settings", "termination", "starts", "best_start"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  ASSERT_TRUE(j["cost"].is_number_float());
  EXPECT_TRUE(same_bits(j["cost"].get<double>(), best.cost)) << j["cost"];
  ASSERT_TRUE(j["iterations"].is_number_integer());
  int winning_iterations = -1;
  for (const StartReport& s : result.starts) {
    if (s.label == result.best_start) winning_iterations = s.iterations;
  }
  EXPECT_EQ(j["iterations"].get<int>(), winning_iterations);
  EXPECT_GT(j["iterations"].get<int>(), 0);
  ASSERT_TRUE(j["converged"].is_boolean());
  EXPECT_EQ(j["converged"].get<bool>(), is_converged(best.termination));
  EXPECT_EQ(j["termination"], std::string(to_string(best.termination)));
  ASSERT_TRUE(j["solve_ms"].is_number());
  EXPECT_TRUE(same_bits(j["solve_ms"].get<double>(), result.total_ms));
  EXPECT_GT(j["solve_ms"].get<double>(), 0.0);
  const ControlTotals totals = control_totals(best.plan.controls);
  EXPECT_TRUE(same_bits(j["Um"].get<double>(), totals.Um)) << j["Um"];
  EXPECT_TRUE(same_bits(j["Ua"].get<double>(), totals.Ua)) << j["Ua"];
  ASSERT_TRUE(j["final_state"].is_array());
  ASSERT_EQ(j["final_state"].size(), 5u);
  for (int k = 0; k < kStateDim; ++k) {
    EXPECT_TRUE(same_bits(j["final_state"][k].get<double>(), best.plan.states.back()[k])) << k;
  }
  EXPECT_EQ(j["best_start"], result.best_start);
  ASSERT_EQ(j["starts"].size(), result.starts.size());
  EXPECT_GT(result.starts.size(), 1u) << "the default plan tries several starts";
  // Each start's continuation stages, as the plan reported them (the zero start has some).
  for (std::size_t k = 0; k < result.starts.size(); ++k) {
    const std::vector<engine::StageReport>& stages = result.starts[k].stages;
    const nlohmann::json& listed = j["starts"][k]["stages"];
    ASSERT_EQ(listed.size(), stages.size()) << result.starts[k].label;
    for (std::size_t s = 0; s < stages.size(); ++s) {
      EXPECT_TRUE(same_bits(listed[s]["width"].get<double>(), stages[s].parameter));
      EXPECT_TRUE(same_bits(listed[s]["cost"].get<double>(), stages[s].cost));
      EXPECT_EQ(listed[s]["iterations"].get<int>(), stages[s].iterations);
      EXPECT_EQ(listed[s]["termination"], std::string(to_string(stages[s].termination)));
    }
  }
  EXPECT_FALSE(result.starts.front().stages.empty()) << result.starts.front().label;
}

TEST(PlanSummaryJson, SettingsParseBackToTheSameScenario) {
  const Planned& p = planned();
  const nlohmann::json j = nlohmann::json::parse(p.summary);
  ASSERT_TRUE(j["settings"].is_object());
  const Scenario back = parse_scenario(j["settings"].dump(), "summary settings");
  EXPECT_TRUE(same_scenario(back, p.outcome.scenario)) << j["settings"].dump(2);
  EXPECT_TRUE(same_scenario(back, awkward_case1()));
  EXPECT_EQ(back.name, "case 1, \"quoted\" \xc3\xa9");
}

TEST(PlanSummaryJson, UmAndUaAreTheSumsOfSquaresOverTheCsvControlColumns) {
  const Planned& p = planned();
  const nlohmann::json j = nlohmann::json::parse(p.summary);
  const auto rows = csv_rows(p.csv);
  ASSERT_EQ(rows.size(), 151u);
  double Um = 0.0, Ua = 0.0;
  for (int k = 0; k < 150; ++k) {
    double vv1 = 0.0, vv2 = 0.0, vm = 0.0;
    ASSERT_TRUE(parse_number(rows[k][6], &vv1));
    ASSERT_TRUE(parse_number(rows[k][7], &vv2));
    ASSERT_TRUE(parse_number(rows[k][8], &vm));
    Um += vm * vm;
    Ua += vv1 * vv1 + vv2 * vv2;
  }
  EXPECT_GT(Um, 1.0);
  EXPECT_DOUBLE_EQ(j["Um"].get<double>(), Um);
  EXPECT_DOUBLE_EQ(j["Ua"].get<double>(), Ua);
}

// spectra.csv is the Hann periodogram of trajectory.csv's own tau_a and tau_m columns
// (all N + 1 rows, at the scenario's dt), number for number, and summary.json's
// crossover and bands are those of the same spectra: a plan's files agree with each
// other. Catches a spectrum of the wrong rows (the N control rows only), the wrong dt
// or window, or a summary computed from other data.
TEST(PlanSpectraCsv, IsThePeriodogramOfTheTrajectorysTorqueColumns) {
  const Planned& p = planned();
  std::vector<double> tau_a, tau_m;
  for (const std::vector<std::string>& row : csv_rows(p.csv)) {
    double a = 0.0, m = 0.0;
    ASSERT_TRUE(parse_number(row[9], &a));
    ASSERT_TRUE(parse_number(row[10], &m));
    tau_a.push_back(a);
    tau_m.push_back(m);
  }
  ASSERT_EQ(tau_a.size(), 151u) << "150 steps and the final state";
  const analysis::TorqueSpectra expected = analysis::torque_spectra(tau_a, tau_m, 0.01);
  const std::vector<std::vector<std::string>> rows = csv_rows(plan_spectra_csv(p.outcome));
  EXPECT_EQ(lines_of(plan_spectra_csv(p.outcome))[0], "f,power_tau_a,power_tau_m");
  ASSERT_EQ(rows.size(), 76u) << "bins 0 .. floor(151 / 2)";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_TRUE(field_is(rows[k][0], expected.frequency[k])) << "bin " << k;
    EXPECT_TRUE(field_is(rows[k][1], expected.power_a[k])) << "bin " << k;
    EXPECT_TRUE(field_is(rows[k][2], expected.power_m[k])) << "bin " << k;
  }
  const nlohmann::json j = nlohmann::json::parse(p.summary)["spectra"];
  const analysis::Crossover crossover = analysis::torque_crossover(expected);
  EXPECT_EQ(j["window"], "hann");
  EXPECT_EQ(j["bins"], 76);
  if (crossover.frequency_hz) EXPECT_EQ(j["crossover_hz"].get<double>(), *crossover.frequency_hz);
  else EXPECT_TRUE(j["crossover_hz"].is_null());
  EXPECT_EQ(j["crossover_sign_changes"], crossover.sign_changes);
  // Every bin is in one octave band: the bands' powers add up to the spectra's.
  double a = 0.0, band_a = 0.0;
  for (double power : expected.power_a) a += power;
  for (const nlohmann::json& band : j["bands"]) band_a += band["power_tau_a"].get<double>();
  EXPECT_NEAR(band_a, a, 1e-12 * a);
}

TEST(WritePlanFiles, WritesItsThreeFilesIntoANewNestedFolder) {
  const Planned& p = planned();
  test::TempFolder tmp;
  const std::string folder = tmp / "run/case1";
  write_plan_files(p.outcome, folder);
  EXPECT_EQ(test::read_text(folder + "/trajectory.csv"), p.csv);
  EXPECT_EQ(test::read_text(folder + "/summary.json"), p.summary);
  EXPECT_EQ(test::read_text(folder + "/spectra.csv"), plan_spectra_csv(p.outcome));
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    ++entries;
    static_cast<void>(entry);
  }
  EXPECT_EQ(entries, 3) << "only the three files, no temporaries";
}

TEST(WritePlanFiles, AFolderUnderAFileThrowsOutputErrorNamingIt) {
  const Planned& p = planned();
  test::TempFolder tmp;
  const std::string file = tmp / "plain";
  test::write_text(file, "x");
  const std::string folder = file + "/out";
  try {
    write_plan_files(p.outcome, folder);
    FAIL() << "no OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(folder), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::read_text(file), "x");
}

// nlohmann writes NaN and inf as null, which reads back as no number at all: a
// summary holding one is refused, naming the key, and the old pair stays.
TEST(WritePlanFiles, ANonFiniteNumberIsRefusedNotWrittenAsNull) {
  const Planned& p = planned();
  test::TempFolder tmp;
  const std::string folder = tmp / "out";
  write_plan_files(p.outcome, folder);
  PlanOutcome bad = p.outcome;
  bad.result.best.cost = std::numeric_limits<double>::infinity();
  try {
    write_plan_files(bad, folder);
    FAIL() << "no OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("summary.cost is not finite"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::read_text(folder + "/summary.json"), p.summary);
  EXPECT_EQ(test::read_text(folder + "/trajectory.csv"), p.csv);
}

}  // namespace
}  // namespace has
