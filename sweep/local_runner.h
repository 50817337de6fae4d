// Running a sweep's jobs on this machine: a pool of at most `workers` child processes,
// each job its own `hybrid-studio` process started in the sweep folder with its output
// in its log. Complete jobs are skipped; a failed job is recorded (its log ends with
// the reason, and the exit status or signal is appended) and never stops the others.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "sweep/sweep_folder.h"

namespace has::sweep {

struct RunReport {
  std::size_t skipped = 0;  // already complete
  std::size_t succeeded = 0;
  std::size_t failed = 0;
  double seconds = 0.0;     // wall time of the jobs that ran
};

// Runs every incomplete job of `jobs` from `dir` with `executable`. `progress` gets a
// line at most once a second (and a last one).
RunReport run_jobs_locally(const std::vector<Job>& jobs, const std::string& dir, const std::string& executable,
                           int workers, std::ostream& progress);

}  // namespace has::sweep
