// The tracking figure of a plan folder: `plan` on a tracking scenario draws
// tracking.png through `hybrid-studio figure` (a child process, so that the planning
// executable links no plotting library), the figure is drawn from the folder's files
// alone, a new plan takes the old figure away, and a folder that is not a plan's is
// refused naming the file at fault.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <set>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace has {
namespace {

namespace fs = std::filesystem;
using test::Exited;
using test::lines_of;
using test::png_size;
using test::quoted;
using test::read_text;
using test::split;
using test::studio;
using test::TempFolder;
using test::write_text;

const std::string kTracking = std::string(HAS_APP_DATA_DIR) + "/short_tracking.json";
const std::string kPointToPoint = std::string(HAS_APP_DATA_DIR) + "/short_plan.json";
// app/tracking_figure.cpp's figure: three stacked panels of 1200 x 1300 pixels.
const std::pair<long, long> kFigureSize{1200L, 1300L};

Exited plan(const std::string& scenario, const std::string& out, const TempFolder& tmp,
            const std::string& extra = "") {
  return studio("plan " + quoted(scenario) + " --out " + quoted(out) + " --single-start " + extra, tmp);
}

std::set<std::string> entries_of(const std::string& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.insert(entry.path().filename());
  return names;
}

// The plan writes its three files, then the figure; trajectory.csv carries the sine it
// followed (theta_r = 0.05 + 0.3 sin(2 pi 1.2 t), tests/data/short_tracking.json) as
// theta_ref, which is what the figure draws. Catches a plan that skips the figure, a
// figure of the wrong size, and a reference column that is not the scenario's sine.
TEST(PlanFigure, APlanOfATrackingScenarioDrawsItsFigure) {
  TempFolder tmp;
  const std::string out = tmp / "plan";
  const Exited run = plan(kTracking, out, tmp);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(entries_of(out), (std::set<std::string>{"summary.json", "trajectory.csv", "spectra.csv", "tracking.png"}));
  EXPECT_EQ(png_size(out + "/tracking.png"), kFigureSize);
  EXPECT_NE(run.out.find("wrote " + out + "/tracking.png"), std::string::npos) << run.out;

  const std::vector<std::string> lines = lines_of(read_text(out + "/trajectory.csv"));
  ASSERT_EQ(lines.front(), std::string(test::kCsvHeader) + ",theta_ref,omega_ref");
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::vector<std::string> cells = split(lines[k], ',');
    ASSERT_EQ(cells.size(), 15u) << lines[k];
    const double t = std::stod(cells[0]), w = 2.0 * std::numbers::pi * 1.2;
    // Written with 17 digits from the cost's own reference: equal to round-off of sin.
    EXPECT_NEAR(std::stod(cells[13]), 0.05 + 0.3 * std::sin(w * t), 1e-12) << "row " << k;
    EXPECT_NEAR(std::stod(cells[14]), 0.3 * w * std::cos(w * t), 1e-12) << "row " << k;
  }
}

// `figure` draws any plan folder, also a point-to-point one (its reference is the
// target's angle), into --out; `plan` of a point-to-point scenario draws nothing and
// keeps the 13 columns. Catches the command depending on a tracking summary, and a
// point-to-point plan that pays for a figure nobody asked for.
TEST(PlanFigure, TheFigureCommandDrawsAnyPlanFolder) {
  TempFolder tmp;
  const std::string out = tmp / "p2p";
  ASSERT_EQ(plan(kPointToPoint, out, tmp).exit_code, 0);
  EXPECT_EQ(entries_of(out), (std::set<std::string>{"summary.json", "trajectory.csv", "spectra.csv"}));
  EXPECT_EQ(lines_of(read_text(out + "/trajectory.csv")).front(), test::kCsvHeader);
  const std::string png = tmp / "elsewhere.png";
  const Exited run = studio("figure " + quoted(out) + " --out " + quoted(png), tmp);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(png_size(png), kFigureSize);
  EXPECT_FALSE(fs::exists(out + "/tracking.png")) << "--out names where it goes";
}

// A new plan into the folder takes the old figure with the old files (it was drawn from
// them); with --no-figure none is drawn. Catches a stale figure beside a newer plan, and
// a plan folder that refuses its own figure as a foreign file.
TEST(PlanFigure, ANewPlanTakesTheOldFigureAway) {
  TempFolder tmp;
  const std::string out = tmp / "plan";
  ASSERT_EQ(plan(kTracking, out, tmp).exit_code, 0);
  ASSERT_TRUE(fs::exists(out + "/tracking.png"));
  const Exited again = plan(kTracking, out, tmp, "--no-figure");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(entries_of(out), (std::set<std::string>{"summary.json", "trajectory.csv", "spectra.csv"}));
}

// Without hybrid-studio-gui beside the planning executable the figure cannot be drawn:
// the plan's three files stay whole and of one plan, no figure appears, the exit status
// is 3 (not 1, which means nothing was written) and the message says how to draw it.
TEST(PlanFigure, AFigureThatFailsLeavesThePlanWholeAndExitsThree) {
  TempFolder tmp;
  const std::string alone = tmp / "bin";
  fs::create_directories(alone);
  fs::copy_file(HAS_STUDIO_EXE, alone + "/hybrid-studio");
  const std::string out = tmp / "plan";
  const std::string command = quoted(alone + "/hybrid-studio") + " plan " + quoted(kTracking) + " --out " +
                              quoted(out) + " --single-start >" + quoted(tmp / "o.txt") + " 2>" +
                              quoted(tmp / "e.txt");
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  const std::string err = read_text(tmp / "e.txt");
  EXPECT_NE(err.find("hybrid-studio figure " + out), std::string::npos) << err;
  EXPECT_EQ(entries_of(out), (std::set<std::string>{"summary.json", "trajectory.csv", "spectra.csv"}));
  // Of one plan: 51 rows (the header and N + 1 = 51 states) give 26 bins.
  EXPECT_EQ(lines_of(read_text(out + "/trajectory.csv")).size(), 52u);
  EXPECT_EQ(lines_of(read_text(out + "/spectra.csv")).size(), 27u);
  EXPECT_NO_THROW(nlohmann::json::parse(read_text(out + "/summary.json")));
}

// A folder that is not a plan's: each missing file is named, a malformed cell by line
// and column, files of two different plans are refused; nothing is drawn.
TEST(PlanFigure, ABadPlanFolderExitsNonZeroNamingTheFile) {
  TempFolder tmp;
  const std::string good = tmp / "good";
  ASSERT_EQ(plan(kTracking, good, tmp, "--no-figure").exit_code, 0);
  const std::string other = tmp / "other";  // a plan of another length (0.5 s, not 0.3 s)
  nlohmann::json shorter = nlohmann::json::parse(read_text(kTracking));
  shorter["horizon_s"] = 0.3;
  write_text(tmp / "shorter.json", shorter.dump());
  ASSERT_EQ(plan(tmp / "shorter.json", other, tmp, "--no-figure").exit_code, 0);

  struct Case {
    std::string label, expected;
    std::function<void(const std::string&)> damage;
  };
  const std::vector<Case> cases = {
      {"no summary", "summary.json: missing", [](const std::string& d) { fs::remove(d + "/summary.json"); }},
      {"no trajectory", "trajectory.csv: missing", [](const std::string& d) { fs::remove(d + "/trajectory.csv"); }},
      {"no spectra", "spectra.csv: missing", [](const std::string& d) { fs::remove(d + "/spectra.csv"); }},
      {"bad cell", "trajectory.csv: line 3, column theta: \"x\"",
       [](const std::string& d) {
         std::vector<std::string> lines = lines_of(read_text(d + "/trajectory.csv"));
         std::vector<std::string> cells = split(lines[2], ',');
         cells[1] = "x";
         lines[2].clear();
         for (std::size_t c = 0; c < cells.size(); ++c) lines[2] += (c ? "," : "") + cells[c];
         std::string text;
         for (const std::string& l : lines) text += l + "\n";
         write_text(d + "/trajectory.csv", text);
       }},
      {"two plans", "not of one plan",
       [&other](const std::string& d) {
         fs::copy_file(other + "/spectra.csv", d + "/spectra.csv", fs::copy_options::overwrite_existing);
       }},
  };
  for (const Case& c : cases) {
    const std::string folder = tmp / ("damaged_" + std::to_string(&c - cases.data()));
    fs::copy(good, folder);
    c.damage(folder);
    const Exited run = studio("figure " + quoted(folder), tmp);
    EXPECT_NE(run.exit_code, 0) << c.label;
    EXPECT_NE(run.exit_code, -1) << c.label << ": crashed";
    EXPECT_NE(run.err.find(c.expected), std::string::npos) << c.label << ": expected " << c.expected << " in " << run.err;
    EXPECT_FALSE(fs::exists(folder + "/tracking.png")) << c.label;
  }
  const Exited missing = studio("figure " + quoted(tmp / "no_such_plan"), tmp);
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.err.find("no_such_plan/summary.json: missing"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace has
