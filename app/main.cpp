// hybrid-studio: the command line of Hybrid Actuator Studio.
//   hybrid-studio plan SCENARIO.json --out DIR   one problem: DIR/summary.json, DIR/trajectory.csv
//   hybrid-studio certify SCENARIO.json --out DIR   the plan checked by IPOPT (app/certify_command.h)
//   hybrid-studio reproduce --out DIR            the paper's six runs, Table III, Fig. 3, Fig. 4
//   hybrid-studio record SCENARIO.json --out FILE.mp4      a video of the plan run on the plant
//   hybrid-studio screenshot SCENARIO.json --out FILE.png  a still of the scene
//   hybrid-studio studio [SETTINGS.json] [--script FILE] [--headless]  the interactive studio
// Every failure prints one line naming the problem and exits non-zero.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <mutex>

#include <unistd.h>
#include <iostream>

#include "app/certify_command.h"
#include "app/output_files.h"
#include "app/plan_files.h"
#include "app/planning.h"
#include "app/record.h"
#include "app/reproduce.h"
#include "app/studio/key_bindings.h"
#include "app/studio/studio_main.h"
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

int plan_command(const std::string& scenario_path, const std::string& out, bool single_start,
                 double budget_s) {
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
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Hybrid Actuator Studio: optimal torque sharing of a pneumatic-electric ankle"};
  app.require_subcommand(1);

  std::string scenario_path, plan_out;
  bool single_start = false;
  CLI::App* plan = app.add_subcommand("plan", "Plan one scenario file");
  plan->add_option("scenario", scenario_path, "Scenario JSON file")->required();
  plan->add_option("--out", plan_out, "Output folder")->required();
  plan->add_flag("--single-start", single_start,
                 "One ILQG solve from zero controls, without the escape from poor optima");
  double budget_s = 120.0;
  plan->add_option("--budget", budget_s,
                   "Wall-clock budget in seconds (default 120): when it ends the search, the best plan "
                   "found so far is written, and summary.json says so")
      ->check(CLI::Range(0.001, 86400.0));

  std::string certify_scenario, certify_out;
  bool certify_single_start = false;
  CLI::App* certify = app.add_subcommand("certify", "Check a scenario's plan against IPOPT from several starts");
  certify->add_option("scenario", certify_scenario, "Scenario JSON file")->required();
  certify->add_option("--out", certify_out, "Output folder")->required();
  certify->add_flag("--single-start", certify_single_start,
                    "Certify the single-start plan (one ILQG solve from zero controls)");

  std::string reproduce_out;
  CLI::App* reproduce = app.add_subcommand("reproduce", "Reproduce the paper's experiments");
  reproduce->add_option("--out", reproduce_out, "Output folder")->required();

  std::string record_scenario, record_out;
  CLI::App* record = app.add_subcommand("record", "Record an MP4 of a scenario run on the plant");
  record->add_option("scenario", record_scenario, "Scenario JSON file")->required();
  record->add_option("--out", record_out, "Output video (.mp4); the trajectory goes beside it as .csv")->required();

  std::string shot_scenario, shot_out;
  CLI::App* screenshot = app.add_subcommand("screenshot", "Render a still of a scenario");
  screenshot->add_option("scenario", shot_scenario, "Scenario JSON file")->required();
  screenshot->add_option("--out", shot_out, "Output image (.png)")->required();

  has::studio::StudioOptions studio_options;
  std::string studio_size;
  CLI::App* studio = app.add_subcommand("studio", "Open the interactive studio (window, or headless with a script)");
  studio->add_option("settings", studio_options.settings, "Settings (a scenario JSON file); default: the paper's Case 1");
  studio->add_option("--script", studio_options.script, "Session script to run (see docs/user-guide.md)");
  studio->add_flag("--headless", studio_options.headless, "Draw offscreen through OSMesa, no window (needs --script)");
  studio->add_option("--size", studio_size, "Window or frame size, WIDTHxHEIGHT (default 1280x800)");
  studio->add_option("--samples", studio_options.samples, "Multisampling of the window (default 0)")
      ->check(CLI::Range(0, 16));
  bool print_keys = false;
  studio->add_flag("--print-keys", print_keys, "Print every key and mouse action as a Markdown table, and exit");

  CLI11_PARSE(app, argc, argv);
  if (*studio && print_keys) {
    std::fputs(has::studio::bindings_markdown().c_str(), stdout);
    return 0;
  }
  if (*studio) {
    if (!studio_size.empty()) {
      int w = 0, h = 0;
      char tail = 0;
      if (std::sscanf(studio_size.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 320 || h < 240 ||
          w > 1920 || h > 1080) {
        std::fprintf(stderr, "hybrid-studio: error: --size %s: expected WIDTHxHEIGHT within 320x240 and 1920x1080\n",
                     studio_size.c_str());
        return 1;
      }
      studio_options.width = w;
      studio_options.height = h;
    }
    return has::studio::run_studio(studio_options);
  }
  try {
    if (*plan) return plan_command(scenario_path, plan_out, single_start, budget_s);
    if (*certify) {
      has::certify_scenario_file(certify_scenario, certify_out, certify_single_start, std::cout);
      return 0;
    }
    if (*record) {
      has::record_video(has::load_scenario(record_scenario), record_out, std::cerr);
      std::printf("wrote %s\n", record_out.c_str());
      return 0;
    }
    if (*screenshot) {
      has::take_screenshot(has::load_scenario(shot_scenario), shot_out);
      std::printf("wrote %s\n", shot_out.c_str());
      return 0;
    }
    if (*reproduce) {
      has::reproduce_paper(reproduce_out, std::cout);
      return 0;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hybrid-studio: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
