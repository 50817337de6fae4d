// hybrid-studio: the command line of Hybrid Actuator Studio.
//   hybrid-studio plan SCENARIO.json --out DIR   one problem: DIR/summary.json, DIR/trajectory.csv,
//        DIR/spectra.csv, and for a tracking scenario DIR/tracking.png (drawn by
//        `hybrid-studio figure DIR` in a child process; exit 3 when only it failed)
//   hybrid-studio certify SCENARIO.json --out DIR   the plan checked by IPOPT (app/certify_command.h)
//   hybrid-studio sweep MANIFEST.json --out DIR [--emit local|parallel|slurm]   a study (sweep/)
//   hybrid-studio reproduce | record | screenshot | studio | merge | figure ...
//        the commands that draw: handed to hybrid-studio-gui beside this executable
//        (app/gui_handoff.h), so this one links no GL and no plotting library.
// Every failure prints one line naming the problem and exits non-zero.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <thread>

#include <unistd.h>
#include <iostream>

#include "app/certify_command.h"
#include "app/output_files.h"
#include "app/plan_files.h"
#include "app/planning.h"
#include "app/gui_handoff.h"
#include "sweep/expand.h"
#include "sweep/local_runner.h"
#include "sweep/manifest.h"
#include "sweep/sweep_folder.h"
#include "scenario/scenario_json.h"

namespace {

// Progress on the terminal for plans that take more than a second: at most one line
// a second, from the solving threads (serialised here); only when stderr is a
// terminal, so logs and scripts see just the result.
class TerminalProgress {
 public:
  has::PlanHooks hooks() {
    has::PlanHooks h;
    if (!isatty(STDERR_FILENO)) return h;
    h.on_progress = [this](const std::string& start, int iteration, double cost) {
      std::lock_guard<std::mutex> lock(mutex_);
      const double s = std::chrono::duration<double>(Clock::now() - begin_).count();
      if (s < next_s_) return;
      next_s_ = s + 1.0;
      std::fprintf(stderr, "plan: %.0f s  start %s  iteration %d  cost %.6g\n", s, start.c_str(), iteration, cost);
    };
    return h;
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::mutex mutex_;
  Clock::time_point begin_ = Clock::now();
  double next_s_ = 1.0;
};

// Exit status of a plan whose files are written but whose tracking figure is not.
constexpr int kPlanWithoutFigure = 3;

// The tracking figure, drawn from the written folder by hybrid-studio-gui, so that this
// process links no plotting library. The plan's files are already whole and of one
// plan; a failure here leaves them as they are (and no figure: the swap took any old one).
int draw_figure(const std::string& out) {
  const std::string why = has::run_gui_child({"figure", out});
  if (why.empty()) return 0;
  std::fprintf(stderr,
               "hybrid-studio: error: the plan is written to %s (summary.json, trajectory.csv, spectra.csv), "
               "but not its tracking figure: %s; draw it with `hybrid-studio figure %s`, or plan with --no-figure\n",
               out.c_str(), why.c_str(), out.c_str());
  return kPlanWithoutFigure;
}

int plan_command(const std::string& scenario_path, const std::string& out, bool single_start,
                 double budget_s, bool no_figure) {
  const has::Scenario scenario = has::load_scenario(scenario_path);
  const has::ModelPtr m = has::load_scenario_model(scenario);
  has::ensure_plan_folder(out);  // before the solve, so a bad folder fails at once
  has::EscapeOptions escape;
  escape.enabled = !single_start;
  escape.budget_ms = 1000.0 * budget_s;
  TerminalProgress progress;
  const has::PlanOutcome outcome = has::run_plan(scenario, m.get(), escape, progress.hooks());
  if (const std::string problem = has::plan_finiteness_problem(outcome.result); !problem.empty()) {
    std::fprintf(stderr, "hybrid-studio: error: %s: no plan: %s; nothing was written to %s\n",
                 scenario_path.c_str(), problem.c_str(), out.c_str());
    return 1;
  }
  has::write_plan_files(outcome, out);
  const has::IlqgResult& best = outcome.result.best;
  const has::ControlTotals totals = has::control_totals(best.plan.controls);
  std::printf("cost %.6g  (%s%s, best start: %s)  Um %.1f  Ua %.1f  %.1f ms\nwrote %s\n", best.cost,
              std::string(has::to_string(best.termination)).c_str(),
              outcome.result.budget_exhausted ? "; the time budget ended the search" : "",
              outcome.result.best_start.c_str(), totals.Um, totals.Ua, outcome.result.total_ms,
              out.c_str());
  if (!has::is_tracking(scenario) || no_figure) return 0;
  return draw_figure(out);
}

struct SweepOptions {
  std::string manifest, out, emit = "local";
  int jobs = 0;  // 0 = every core
  int chunk = 0; // 0 = as many cases per Slurm task as keep the array within 1000 tasks
};

int sweep_command(const SweepOptions& o) {
  namespace sw = has::sweep;
  const sw::Manifest manifest = sw::load_manifest(o.manifest);
  const sw::Expansion expansion = sw::expand_manifest(manifest);  // every case checked first
  const std::vector<sw::Job> jobs = sw::make_jobs(expansion, manifest.plan);
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();  // the jobs run this one
  const std::string dir = std::filesystem::absolute(o.out).lexically_normal().string();
  sw::write_sweep_folder(dir, manifest, expansion, jobs, self);
  std::printf("sweep: %zu cases in %s/cases, jobs in %s/jobs.txt\n", jobs.size(), dir.c_str(), dir.c_str());
  if (o.emit == "parallel") {
    std::printf("run them with GNU parallel (on more hosts: add --sshloginfile FILE):\n"
                "  parallel --jobs %d --joblog %s/parallel.joblog < %s/jobs.txt\n"
                "then: hybrid-studio merge %s\n",
                o.jobs > 0 ? o.jobs : static_cast<int>(std::thread::hardware_concurrency()), dir.c_str(), dir.c_str(),
                dir.c_str());
    return 0;
  }
  if (o.emit == "slurm") {
    const std::size_t chunk = o.chunk > 0 ? static_cast<std::size_t>(o.chunk) : std::max<std::size_t>(1, (jobs.size() + 999) / 1000);
    const std::string script = sw::write_slurm_script(dir, jobs.size(), chunk);
    std::printf("submit the job array (%zu tasks of %zu cases): sbatch %s\nthen: hybrid-studio merge %s\n",
                (jobs.size() + chunk - 1) / chunk, chunk, script.c_str(), dir.c_str());
    return 0;
  }
  const int workers = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const sw::RunReport r = sw::run_jobs_locally(jobs, dir, self, workers, std::cerr);
  std::printf("sweep: %zu ran in %.1f s on %d workers (%zu ok, %zu failed), %zu were already complete\n"
              "then: hybrid-studio merge %s\n",
              r.succeeded + r.failed, r.seconds, workers, r.succeeded, r.failed, r.skipped, dir.c_str());
  if (r.failed > 0) {
    std::fprintf(stderr, "hybrid-studio: error: %zu of %zu jobs failed (each reason is in %s/logs; merge lists them)\n",
                 r.failed, jobs.size(), dir.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && has::is_gui_command(argv[1])) return has::exec_gui(argv);

  CLI::App app{"Hybrid Actuator Studio: optimal torque sharing of a pneumatic-electric ankle"};
  app.require_subcommand(1);

  std::string scenario_path, plan_out;
  bool single_start = false;
  CLI::App* plan = app.add_subcommand("plan", "Plan one scenario file");
  plan->add_option("scenario", scenario_path, "Scenario JSON file")->required();
  plan->add_option("--out", plan_out, "Output folder")->required();
  plan->add_flag("--single-start", single_start,
                 "One ILQG solve from zero controls, without the escape from poor optima");
  bool no_figure = false;
  plan->add_flag("--no-figure", no_figure,
                 "Do not draw a tracking scenario's figure (tracking.png; `hybrid-studio figure DIR` draws it later)");
  double budget_s = 120.0;
  plan->add_option("--budget", budget_s,
                   "Wall-clock budget in seconds (default 120): when it ends the search, the best plan "
                   "found so far is written, and summary.json says so")
      ->check(CLI::Range(1e-6, 86400.0));

  std::string certify_scenario, certify_out;
  bool certify_single_start = false;
  CLI::App* certify = app.add_subcommand("certify", "Check a scenario's plan against IPOPT from several starts");
  certify->add_option("scenario", certify_scenario, "Scenario JSON file")->required();
  certify->add_option("--out", certify_out, "Output folder")->required();
  certify->add_flag("--single-start", certify_single_start,
                    "Certify the single-start plan (one ILQG solve from zero controls)");

  SweepOptions sweep_options;
  CLI::App* sweep = app.add_subcommand("sweep", "Expand a sweep manifest into plan jobs and run them (or emit them)");
  sweep->add_option("manifest", sweep_options.manifest, "Sweep manifest JSON file")->required();
  sweep->add_option("--out", sweep_options.out, "Sweep folder (a new or empty one, or this sweep's to resume)")
      ->required();
  sweep->add_option("--emit", sweep_options.emit,
                    "local (default: run on this machine), parallel (a GNU parallel job file), "
                    "slurm (an sbatch job-array script)")
      ->check(CLI::IsMember({"local", "parallel", "slurm"}));
  sweep->add_option("--jobs", sweep_options.jobs, "Jobs at once (default: every core)")->check(CLI::Range(1, 4096));
  sweep->add_option("--chunk", sweep_options.chunk, "Cases per Slurm array task")->check(CLI::Range(1, 1000000));

  // Listed in --help; never parsed here (main hands them over before parsing).
  for (const has::GuiCommand& c : has::kGuiCommands)
    app.add_subcommand(std::string(c.name), std::string(c.help))->allow_extras();

  CLI11_PARSE(app, argc, argv);
  try {
    if (*plan) return plan_command(scenario_path, plan_out, single_start, budget_s, no_figure);
    if (*sweep) return sweep_command(sweep_options);
    if (*certify) {
      has::certify_scenario_file(certify_scenario, certify_out, certify_single_start, std::cout);
      return 0;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hybrid-studio: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
