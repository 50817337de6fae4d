// `hybrid-studio sweep` and `hybrid-studio merge` run as a user would: the folder they
// write, a failing job that stops no other, resuming (after a fix, after a kill), the
// merged table and figures, bad manifests refused before anything is written, and a
// real GNU parallel run of the emitted job file.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/app/test_support.h"

namespace has::test {
namespace {

namespace fs = std::filesystem;

// Four short single-start plans (20 steps of the paper's plant): fast enough for CI,
// with two axes so merge has a heat map. Wu[2] and ki are distinct, non-default values.
const char* kManifest = R"({
  "base": {"x0": [-0.7, 0.3, 0, 0, 0], "horizon_s": 0.2, "dt": 0.01},
  "axes": {"Wu[2]": {"values": [0.0003, 0.003]}, "ki": {"log": {"from": 1.5, "to": 3, "count": 2}}},
  "plan": {"single_start": true, "budget_s": 30}
})";

std::map<std::string, std::map<std::string, std::string>> merged_rows(const fs::path& csv) {
  const std::vector<std::string> lines = lines_of(read_text(csv));
  std::map<std::string, std::map<std::string, std::string>> rows;
  if (lines.empty()) return rows;
  const std::vector<std::string> header = split(lines[0], ',');
  for (std::size_t k = 1; k < lines.size(); ++k) {
    // The reason (last column) may hold commas inside quotes: split the rest first.
    const std::vector<std::string> fields = split(lines[k], ',');
    std::map<std::string, std::string>& row = rows[fields[0]];
    for (std::size_t f = 0; f + 1 < header.size() && f < fields.size(); ++f) row[header[f]] = fields[f];
    std::string reason;
    for (std::size_t f = header.size() - 1; f < fields.size(); ++f) reason += (reason.empty() ? "" : ",") + fields[f];
    row["reason"] = reason;
  }
  return rows;
}

bool is_png(const fs::path& p) {
  const std::string head = read_text(p).substr(0, 8);
  return head == std::string("\x89PNG\r\n\x1a\n", 8);
}

TEST(SweepCommand, RunsEveryCaseRecordsAFailureWithItsReasonAndResumes) {
  TempFolder tmp;
  write_text(tmp / "sweep.json", kManifest);
  const fs::path dir = tmp.path() / "out";
  // c0002's result folder holds a file of the user's: its plan refuses to replace it,
  // after expansion, so exactly that job fails.
  fs::create_directories(dir / "results" / "c0002");
  write_text(dir / "results" / "c0002" / "notes.txt", "mine");
  Exited first = studio("sweep " + quoted(tmp / "sweep.json") + " --out " + quoted(dir.string()), tmp);
  // A folder that is not empty and holds no sweep is refused (nothing of the user's lost).
  EXPECT_EQ(first.exit_code, 1) << first.err;
  EXPECT_NE(first.err.find("is not empty and holds no sweep"), std::string::npos) << first.err;
  EXPECT_EQ(read_text(dir / "results" / "c0002" / "notes.txt"), "mine");
  fs::remove_all(dir);

  Exited run = studio("sweep " + quoted(tmp / "sweep.json") + " --out " + quoted(dir.string()) + " --jobs 2", tmp);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_EQ(lines_of(read_text(dir / "jobs.txt")).size(), 4u);
  for (const char* c : {"c0000", "c0001", "c0002", "c0003"}) {
    EXPECT_TRUE(fs::exists(dir / "cases" / (std::string(c) + ".json"))) << c;
    EXPECT_TRUE(fs::exists(dir / "cases" / (std::string(c) + ".xml"))) << c;  // ki is a model axis
    EXPECT_TRUE(fs::exists(dir / "results" / c / "summary.json")) << c;
  }
  // Now break one job and re-run the sweep from scratch on a copy.
  const fs::path again = tmp.path() / "again";
  Exited expanded = studio("sweep " + quoted(tmp / "sweep.json") + " --out " + quoted(again.string()) + " --emit parallel", tmp);
  ASSERT_EQ(expanded.exit_code, 0) << expanded.err;
  EXPECT_FALSE(fs::exists(again / "results" / "c0000" / "summary.json"));  // --emit runs nothing
  fs::create_directories(again / "results" / "c0002");
  write_text(again / "results" / "c0002" / "notes.txt", "mine");
  Exited broken = studio("sweep " + quoted(tmp / "sweep.json") + " --out " + quoted(again.string()) + " --jobs 2", tmp);
  EXPECT_EQ(broken.exit_code, 1);
  EXPECT_NE(broken.err.find("1 of 4 jobs failed"), std::string::npos) << broken.err;
  for (const char* c : {"c0000", "c0001", "c0003"}) EXPECT_TRUE(fs::exists(again / "results" / c / "summary.json")) << c;
  EXPECT_EQ(read_text(again / "results" / "c0002" / "notes.txt"), "mine");

  Exited merged = studio("merge " + quoted(again.string()), tmp);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_NE(merged.out.find("4 cases: 3 ok, 1 failed, 0 not run"), std::string::npos) << merged.out;
  auto rows = merged_rows(again / "merged.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows["c0002"]["status"], "failed");
  EXPECT_NE(rows["c0002"]["reason"].find("notes.txt"), std::string::npos) << rows["c0002"]["reason"];
  EXPECT_NE(rows["c0002"]["reason"].find("exited with status 1"), std::string::npos) << rows["c0002"]["reason"];
  EXPECT_EQ(rows["c0002"]["cost"], "");
  // The merged values are the plans' own: compare one row with its summary.json.
  const auto s = nlohmann::json::parse(read_text(again / "results" / "c0001" / "summary.json"));
  EXPECT_EQ(rows["c0001"]["Wu[2]"], "0.0003");
  EXPECT_EQ(rows["c0001"]["ki"], "3");
  // (written as the shortest decimal that reads back as the same double: exact)
  EXPECT_EQ(std::stod(rows["c0001"]["cost"]), s["cost"].get<double>());
  EXPECT_EQ(std::stod(rows["c0001"]["Um"]), s["Um"].get<double>());
  EXPECT_EQ(std::stod(rows["c0001"]["Ua"]), s["Ua"].get<double>());
  EXPECT_EQ(std::stod(rows["c0001"]["terminal_error"]), std::abs(s["final_state"][0].get<double>()));  // x_des = 0
  EXPECT_EQ(std::stod(rows["c0001"]["iterations"]), s["iterations"].get<double>());
  EXPECT_EQ(std::stod(rows["c0001"]["time_ms"]), s["solve_ms"].get<double>());
  // The model axis reached the planner: the summary's settings name the case's MJCF,
  // and the stronger motor (ki 3 against 1.5, its voltage at the bound in both over
  // this short horizon) ends nearer the target at a lower cost.
  EXPECT_EQ(s["settings"]["model"], "cases/c0001.xml");
  EXPECT_LT(std::stod(rows["c0001"]["terminal_error"]), std::stod(rows["c0000"]["terminal_error"]));
  EXPECT_LT(std::stod(rows["c0001"]["cost"]), std::stod(rows["c0000"]["cost"]));
  EXPECT_TRUE(is_png(again / "pareto.png"));
  EXPECT_TRUE(is_png(again / "heatmap.png"));
  // A typo in an option writes nothing (merged.csv keeps its time).
  const auto merged_time = fs::last_write_time(again / "merged.csv");
  Exited bad_axis = studio("merge " + quoted(again.string()) + " --color kj", tmp);
  EXPECT_EQ(bad_axis.exit_code, 1);
  EXPECT_NE(bad_axis.err.find("--color: no axis \"kj\""), std::string::npos) << bad_axis.err;
  Exited bad_heat = studio("merge " + quoted(again.string()) + " --heat ki,Wu", tmp);
  EXPECT_EQ(bad_heat.exit_code, 1);
  EXPECT_NE(bad_heat.err.find("--heat: no axis \"Wu\""), std::string::npos) << bad_heat.err;
  EXPECT_EQ(fs::last_write_time(again / "merged.csv"), merged_time);

  // Fixed by the user: the sweep resumes, running only the failed job.
  fs::remove(again / "results" / "c0002" / "notes.txt");
  struct stat before{};
  ASSERT_EQ(stat((again / "results" / "c0000" / "summary.json").c_str(), &before), 0);
  Exited resumed = studio("sweep " + quoted(tmp / "sweep.json") + " --out " + quoted(again.string()), tmp);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("1 ran"), std::string::npos) << resumed.out;
  EXPECT_NE(resumed.out.find("3 were already complete"), std::string::npos) << resumed.out;
  struct stat after{};
  ASSERT_EQ(stat((again / "results" / "c0000" / "summary.json").c_str(), &after), 0);
  EXPECT_EQ(before.st_ino, after.st_ino);  // not re-planned
  EXPECT_TRUE(fs::exists(again / "results" / "c0002" / "summary.json"));

  // Another manifest into the same folder is refused: results never mix.
  std::string other = kManifest;
  other.replace(other.find("0.003]"), 6, "0.004]");
  write_text(tmp / "other.json", other);
  Exited mixed = studio("sweep " + quoted(tmp / "other.json") + " --out " + quoted(again.string()), tmp);
  EXPECT_EQ(mixed.exit_code, 1);
  EXPECT_NE(mixed.err.find("holds a different sweep"), std::string::npos) << mixed.err;
}

TEST(SweepCommand, AKilledSweepResumesWhereItStopped) {
  TempFolder tmp;
  // Twelve cases on one worker, so the kill lands with most of them still to run.
  write_text(tmp / "sweep.json", R"({
    "base": {"x0": [-0.7, 0.3, 0, 0, 0], "horizon_s": 0.2, "dt": 0.01},
    "axes": {"Wu[2]": {"linear": {"from": 0.0002, "to": 0.0013, "count": 12}}},
    "plan": {"single_start": true, "budget_s": 30}})");
  const fs::path dir = tmp.path() / "out";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setpgid(0, 0);
    freopen("/dev/null", "w", stdout);
    freopen("/dev/null", "w", stderr);
    execl(HAS_STUDIO_EXE, HAS_STUDIO_EXE, "sweep", (tmp / "sweep.json").c_str(), "--out", dir.c_str(), "--jobs", "1",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);
  // Kill the whole process group (the sweep and its running job) after the first result.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(dir / "results" / "c0000" / "summary.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(-pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(fs::exists(dir / "results" / "c0000" / "summary.json"));
  char name[16];  // room for any int, so -Wformat-truncation (an error in the ASan build) holds
  std::size_t complete = 0;
  for (int k = 0; k < 12; ++k) {
    std::snprintf(name, sizeof name, "c%04d", k);
    complete += fs::exists(dir / "results" / name / "summary.json");
  }
  ASSERT_LT(complete, 12u) << "the sweep finished before the kill; the test proves nothing";
  Exited resumed = studio("sweep " + quoted(tmp / "sweep.json") + " --out " + quoted(dir.string()), tmp);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find(std::to_string(complete) + " were already complete"), std::string::npos) << resumed.out;
  for (int k = 0; k < 12; ++k) {
    std::snprintf(name, sizeof name, "c%04d", k);
    EXPECT_TRUE(fs::exists(dir / "results" / name / "summary.json")) << name;
  }
}

TEST(SweepCommand, ABadManifestIsRefusedBeforeAnythingIsWritten) {
  TempFolder tmp;
  const fs::path dir = tmp.path() / "out";
  const std::pair<const char*, const char*> cases[] = {
      {R"({"base": {"horizon_s": 0.2}, "axes": {"gain": {"values": [1, 2]}}})", "axis \"gain\": unknown"},
      {R"({"base": {"horizon_s": 0.2}, "axes": {"ki": {"linear": {"from": 1, "to": 2, "count": 0}}}})", "axis \"ki\" linear count: an empty range"},
      {R"({"base": {"horizon_s": 0.2}, "axes": {"dt": {"values": [0.01, 0.03]}}})", "axis \"dt\" value 0.03"},
  };
  for (const auto& [manifest, message] : cases) {
    write_text(tmp / "m.json", manifest);
    Exited run = studio("sweep " + quoted(tmp / "m.json") + " --out " + quoted(dir.string()), tmp);
    EXPECT_EQ(run.exit_code, 1) << manifest;
    EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(dir)) << manifest;
  }
}

TEST(SweepCommand, TheEmittedJobFileRunsUnderGnuParallel) {
  TempFolder tmp;
  write_text(tmp / "sweep.json", kManifest);
  const fs::path dir = tmp.path() / "out";
  Exited emitted = studio("sweep " + quoted(tmp / "sweep.json") + " --out " + quoted(dir.string()) + " --emit parallel", tmp);
  ASSERT_EQ(emitted.exit_code, 0) << emitted.err;
  EXPECT_NE(emitted.out.find("parallel --jobs"), std::string::npos) << emitted.out;
  const std::string command = "parallel --will-cite --jobs 2 --joblog " + quoted(tmp / "joblog") + " < " +
                              quoted((dir / "jobs.txt").string()) + " > " + quoted(tmp / "parallel.out") + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(tmp / "parallel.out");
  EXPECT_EQ(lines_of(read_text(tmp / "joblog")).size(), 5u);  // a header and the four jobs
  Exited merged = studio("merge " + quoted(dir.string()), tmp);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_NE(merged.out.find("4 cases: 4 ok, 0 failed"), std::string::npos) << merged.out;
  // Run again: every job line sees its result and skips it (the joblog gains 4 quick lines).
  ASSERT_EQ(std::system(command.c_str()), 0);
  for (const auto& [name, row] : merged_rows(dir / "merged.csv")) EXPECT_EQ(row.at("status"), "ok") << name;
}

TEST(GuiHandoff, ADrawingCommandWithoutTheGuiExecutableBesideItSaysWhereItLooked) {
  TempFolder tmp;
  // The lean executable alone in a folder: plan works, record names the missing file.
  const fs::path lone = tmp.path() / "bin" / "hybrid-studio";
  fs::create_directories(lone.parent_path());
  fs::copy_file(HAS_STUDIO_EXE, lone);
  const std::string out = tmp / "out.txt", err = tmp / "err.txt";
  const int status = std::system((quoted(lone.string()) + " record x.json --out x.mp4 >" + quoted(out) + " 2>" +
                                  quoted(err)).c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 127);
  EXPECT_NE(read_text(err).find("record needs " + (lone.parent_path() / "hybrid-studio-gui").string()),
            std::string::npos)
      << read_text(err);
  const int help = std::system((quoted(lone.string()) + " plan --help >" + quoted(out) + " 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(help), 0);
  EXPECT_NE(read_text(out).find("--single-start"), std::string::npos);
}

}  // namespace
}  // namespace has::test
