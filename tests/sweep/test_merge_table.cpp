// Merging in process: an executed run's row (record jobs) computed from its CSV with
// the case's weights, a plan's from its summary, and a case without a result.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sweep/expand.h"
#include "sweep/manifest.h"
#include "sweep/merge_table.h"
#include "sweep/sweep_folder.h"
#include "tests/app/test_support.h"

namespace has::sweep {
namespace {

namespace fs = std::filesystem;

TEST(SweepMerge, AnExecutedRunsRowComesFromItsCsvUnderTheCasesWeights) {
  test::TempFolder tmp;
  // A run axis (run_mode) makes the jobs `record` runs; distinct weights and target.
  const Manifest m = parse_manifest(R"({"base": {"x0": [-0.7, 0.3, 0, 0, 0], "x_des": [0.1, 0, 0, 0, 0],
      "Wx": [30, 4, 0, 0, 0], "Wu": [0.2, 0.3, 0.005], "horizon_s": 0.2, "dt": 0.01},
      "axes": {"run_mode": {"values": ["open_loop", "mpc"]}}})", "m.json", "");
  const Expansion e = expand_manifest(m);
  ASSERT_TRUE(e.run_jobs);
  const std::vector<Job> jobs = make_jobs(e, m.plan);
  EXPECT_EQ(jobs[0].args[0], "record");
  const std::string dir = tmp / "sweep";
  write_sweep_folder(dir, m, e, jobs, "/bin/false");
  // Two control rows and the final state (control columns empty), as record writes.
  fs::create_directories(fs::path(dir) / "results" / "c0000");
  test::write_text(fs::path(dir) / "results" / "c0000" / "run.csv",
                   "t,theta,omega,P1,P2,i,vv1,vv2,vm,tau_a,tau_m,h1,h2,disturbance\n"
                   "0,-0.7,0.3,0,0,0,0.5,0.25,-1,0,0,1,1,0\n"
                   "0.01,-0.4,1.5,0.1,0.05,0.2,0.1,0,0.5,0.3,0.4,1,1,0\n"
                   "0.02,-0.2,2,0.2,0.1,0.3,,,,0.2,0.6,1,1,0\n");
  const MergedSweep merged = collect_results(dir);
  ASSERT_EQ(merged.cases.size(), 2u);
  const CaseResult& run = merged.cases[0];
  EXPECT_EQ(run.status, CaseStatus::kOk);
  // Running: 0.01 (0.2*0.25 + 0.3*0.0625 + 0.005*1) + 0.01 (0.2*0.01 + 0 + 0.005*0.25);
  // terminal: 30 (0.1 + 0.2)^2 + 4 * 2^2. Sums of a few products: 1e-12 covers rounding.
  const double running = 0.01 * (0.05 + 0.01875 + 0.005) + 0.01 * (0.002 + 0.00125);
  EXPECT_NEAR(run.cost, running + 30 * 0.09 + 16.0, 1e-12);
  EXPECT_NEAR(run.Ua, 0.25 + 0.0625 + 0.01, 1e-12);
  EXPECT_NEAR(run.Um, 1.0 + 0.25, 1e-12);
  EXPECT_NEAR(run.terminal_error, 0.3, 1e-12);
  EXPECT_NEAR(run.rms_tracking_error, std::sqrt((0.64 + 0.25 + 0.09) / 3), 1e-12);
  // The other case has no result and no log: not run.
  EXPECT_EQ(merged.cases[1].status, CaseStatus::kNotRun);
  EXPECT_EQ(merged.cases[1].axis_values[0], "mpc");
  const std::string csv = merged_csv(merged);
  EXPECT_NE(csv.find("c0001,mpc,not_run,,,,,,,,not run (no log)\n"), std::string::npos) << csv;
}

}  // namespace
}  // namespace has::sweep
