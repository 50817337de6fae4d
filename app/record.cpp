#include "app/record.h"

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "app/output_files.h"
#include "app/planning.h"
#include "app/trajectory_csv.h"
#include "files/atomic_file.h"
#include "render/frame_renderer.h"
#include "render/image_io.h"
#include "render/video_writer.h"
#include "sim/closed_loop.h"

namespace has {
namespace {

std::string title_of(const Scenario& s) {
  std::string title = s.name.empty() ? std::string("ankle") : s.name;
  return title + " - " + std::string(to_string(s.actuators)) + " - " + std::string(to_string(s.run.mode));
}

// Future planned angles from step k on, a tenth of a second apart: the plan's ghosts.
std::vector<double> ghosts_from(const Trajectory& plan, int k) {
  std::vector<double> thetas;
  for (int j = k + 10; j < static_cast<int>(plan.states.size()); j += 10) thetas.push_back(plan.states[j][kTheta]);
  return thetas;
}

// A bar redrawn in place on a terminal; in a log (CI), a line every tenth.
void print_progress(std::ostream& out, int done, int total, bool terminal) {
  constexpr int kWidth = 40;
  const int filled = total > 0 ? done * kWidth / total : kWidth;
  const bool tenth = total < 10 || done % (total / 10) == 0 || done == total;
  if (!terminal && !tenth) return;
  out << (terminal ? "\r" : "") << "recording [" << std::string(filled, '#')
      << std::string(kWidth - filled, ' ') << "] " << done << "/" << total << " frames"
      << (terminal ? "" : "\n") << std::flush;
}

// Everything a run needs: the plan, the planner's model, and the simulation settings.
struct PreparedRun {
  ModelPtr model;
  ModelPtr drawn;  // the simulated plant (overrides applied), so flags and colours match it
  PlanOutcome plan;
  std::unique_ptr<DynamicsModel> planner;
  ClosedLoopSettings settings;
};

PreparedRun prepare(const Scenario& scenario, double duration_s) {
  PreparedRun run;
  run.model = load_scenario_model(scenario);
  run.plan = run_plan(scenario, run.model.get());
  if (const std::string problem = plan_finiteness_problem(run.plan.result); !problem.empty())
    throw std::runtime_error("no plan to run: " + problem);
  run.planner = make_dynamics(scenario, run.model.get());
  run.settings = closed_loop_settings(scenario.run, read_plant_parameters(run.model.get()), duration_s);
  run.drawn.reset(mj_copyModel(nullptr, run.model.get()));
  write_plant_parameters(*run.settings.plant, run.drawn.get());
  return run;
}

// The overlay after step `step`, with the torque history so far.
struct OverlayTracker {
  OverlayInfo info;
  void add(const ExecutedStep& step) {
    info.time = step.t;
    info.tau_a = step.torques.tau_a;
    info.tau_m = step.torques.tau_m;
    info.history_t.push_back(step.t);
    info.history_tau_a.push_back(step.torques.tau_a);
    info.history_tau_m.push_back(step.torques.tau_m);
  }
};

OverlayTracker make_tracker(const Scenario& scenario, const PlanOutcome& plan) {
  OverlayTracker tracker;
  tracker.info.title = title_of(scenario);
  tracker.info.cost = plan.result.best.cost;
  tracker.info.target_theta = scenario.x_des[kTheta];
  return tracker;
}

std::string csv_path_beside(const std::string& video_path) {
  return std::filesystem::path(video_path).replace_extension(".csv").string();
}

std::vector<TrajectoryRow> executed_rows(const ClosedLoopResult& r, const PlantParameters& plant) {
  std::vector<TrajectoryRow> rows;
  for (const ExecutedStep& s : r.steps) rows.push_back({s.t, s.x, s.u, s.torques, s.disturbance});
  rows.push_back({r.final_time, r.final_state, std::nullopt, joint_torques(plant, r.final_state), 0.0});
  return rows;
}

}  // namespace

void record_video(const Scenario& scenario, const std::string& video_path, std::ostream& progress) {
  PreparedRun run = prepare(scenario, scenario.run.duration_s);
  const RunSettings& rs = scenario.run;
  // The writer checks ffmpeg and the folder before anything is simulated.
  VideoWriter video(video_path, rs.width, rs.height, rs.fps);
  AnkleRenderer renderer(run.drawn.get(), rs.width, rs.height);
  OverlayTracker tracker = make_tracker(scenario, run.plan);
  const int total = static_cast<int>(std::floor(rs.duration_s * rs.fps + 1e-9));
  int frame = 0;
  const double dt = scenario.dt;
  const bool terminal = &progress == &std::cerr && isatty(STDERR_FILENO);
  const auto observer = [&](const mjData* d, const ExecutedStep& step) {
    tracker.add(step);
    // Every frame whose time falls in this control step shows this step's state.
    for (; frame < total && frame / rs.fps < step.t + dt - 1e-9; ++frame) {
      const int k = static_cast<int>(std::lround(step.t / dt));
      video.add_frame(renderer.render(d, &tracker.info, ghosts_from(run.plan.result.best.plan, k)));
      print_progress(progress, frame + 1, total, terminal);
    }
  };
  const ClosedLoopResult result = run_closed_loop(run.model.get(), run.plan.problem,
                                                  run.plan.result.best.plan, *run.planner,
                                                  run.settings, observer);
  if (terminal) progress << "\n";
  // The CSV is staged (written and synced) before the video is checked; both then
  // replace their old versions together, or neither does.
  const std::string csv_path = csv_path_beside(video_path);
  try {
    files::StagedFile csv(csv_path);
    csv.write(trajectory_csv(executed_rows(result, *run.settings.plant), true));
    video.finish(&csv);
  } catch (const files::FileError& e) {
    throw OutputError("cannot write " + csv_path + ": " + e.step() + ": " + std::strerror(e.error()) +
                      "; the video " + video_path + " was not replaced either");
  }
}

void take_screenshot(const Scenario& scenario, const std::string& png_path) {
  // Simulate through the step that starts at time_s.
  PreparedRun run = prepare(scenario, scenario.run.time_s + scenario.dt);
  const RunSettings& rs = scenario.run;
  AnkleRenderer renderer(run.drawn.get(), rs.width, rs.height);
  OverlayTracker tracker = make_tracker(scenario, run.plan);
  DataPtr shown(mj_makeData(run.drawn.get()));
  const int wanted = static_cast<int>(std::lround(rs.time_s / scenario.dt));
  const auto observer = [&](const mjData* d, const ExecutedStep& step) {
    if (static_cast<int>(std::lround(step.t / scenario.dt)) > wanted) return;
    tracker.add(step);
    mj_copyData(shown.get(), run.drawn.get(), d);
  };
  run_closed_loop(run.model.get(), run.plan.problem, run.plan.result.best.plan, *run.planner,
                  run.settings, observer);
  write_png(renderer.render(shown.get(), &tracker.info, ghosts_from(run.plan.result.best.plan, wanted)),
            png_path);
}

}  // namespace has
