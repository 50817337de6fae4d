// `hybrid-studio certify SCENARIO.json --out DIR [--single-start]`: plans the scenario
// as `plan` does, certifies the plan (app/certify_problem.h), and writes
//   DIR/summary.json   best_cost, best_start, ilqg_cost, gap, kkt, the starts, times,
//                      the model, the settings;
//   DIR/trajectory.csv the certificate's best trajectory in the plan CSV format.
#pragma once

#include <ostream>
#include <string>

#include "app/certify_problem.h"

namespace has {

std::string certify_summary_json(const CertifyOutcome& outcome);
std::string certify_trajectory_csv(const CertifyOutcome& outcome);

// Writes both files atomically into `folder` (created if missing). Throws OutputError.
void write_certify_files(const CertifyOutcome& outcome, const std::string& folder);

// The whole command: load and check the scenario (the refusals of `plan`), check the
// output folder before any work, plan, certify, write, and print one line of result
// to `out`. Throws on bad input (the message names the problem).
void certify_scenario_file(const std::string& scenario_path, const std::string& folder,
                           bool single_start, std::ostream& out);

}  // namespace has
