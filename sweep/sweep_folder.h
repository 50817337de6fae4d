// The sweep folder, written before any job runs:
//   DIR/sweep.json       the manifest's text, the axis names, the case count, the job kind
//   DIR/cases.csv        name and axis values of every case (what merge reads back)
//   DIR/cases/NAME.json  each case's scenario (and NAME.xml, its MJCF, for Table I axes)
//   DIR/jobs.txt         one shell line per case: an ordinary `hybrid-studio plan` (or
//                        `record`) run from DIR, skipped when its result is complete,
//                        its output in DIR/logs/NAME.log; GNU parallel reads this file
//   DIR/results/NAME/    each job's outputs (summary.json + trajectory.csv of a plan)
// Every file is written atomically; the cases and the jobs are the same on every
// expansion of the same manifest, so a killed sweep resumes by running it again.
#pragma once

#include <string>
#include <vector>

#include "sweep/expand.h"

namespace has::sweep {

struct Job {
  std::string name;               // the case
  std::vector<std::string> args;  // after the executable, paths relative to DIR
  std::string done_file;          // relative to DIR: present = the job is complete
  std::string log;                // relative to DIR: the job's stdout and stderr
};

std::vector<Job> make_jobs(const Expansion& expansion, const PlanOptions& plan);

// The job as one /bin/sh line, run from `dir` with `executable` (absolute paths).
std::string job_shell_line(const Job& job, const std::string& dir, const std::string& executable);

bool job_complete(const Job& job, const std::string& dir);

// Writes the folder (created if missing). Refuses, naming it, a folder that holds a
// different sweep (another manifest text) or files the sweep did not write.
void write_sweep_folder(const std::string& dir, const Manifest& manifest, const Expansion& expansion,
                        const std::vector<Job>& jobs, const std::string& executable);

// DIR/sweep.sbatch: a Slurm job array, task k running jobs.txt lines
// [k * chunk, (k + 1) * chunk) one after the other (a failure does not stop the next).
// Returns the script's path.
std::string write_slurm_script(const std::string& dir, std::size_t job_count, std::size_t chunk);

// The axis names and case rows of DIR/cases.csv (name first). Throws ManifestError.
struct CaseTable {
  std::vector<std::string> axis_names;
  std::vector<std::vector<std::string>> rows;  // name, then one value per axis
  bool run_jobs = false;
};
CaseTable read_case_table(const std::string& dir);

}  // namespace has::sweep
