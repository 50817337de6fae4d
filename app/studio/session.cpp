#include "app/studio/session.h"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <thread>

#include "app/output_files.h"
#include "app/planning.h"
#include "app/trajectory_csv.h"
#include "scenario/scenario_json.h"

namespace has::studio {
namespace {

// At most this many simulated steps per frame: a slow frame drops simulated time
// instead of stalling the next ones.
constexpr int kMaxStepsPerFrame = 200;

bool same_trial(const RunSettings& a, const RunSettings& b) {
  RunSettings x = a, y = b;
  // Only these restart a trial; the rest (duration, pictures) applies as it is.
  x.duration_s = y.duration_s;
  x.width = y.width;
  x.height = y.height;
  x.fps = y.fps;
  x.time_s = y.time_s;
  return same_run_settings(x, y);
}

bool same_plant(const RunSettings& a, const RunSettings& b) {
  RunSettings x, y;
  x.plant = a.plant;
  y.plant = b.plant;
  return same_run_settings(x, y);
}

}  // namespace

std::string absolute_path(const std::string& path) {
  std::error_code ignored;
  const std::filesystem::path full = std::filesystem::absolute(path, ignored);
  return full.empty() ? path : full.lexically_normal().string();
}

void StudioSession::set_speed(double v) { speed = std::clamp(v, kMinSpeed, kMaxSpeed); }

StudioSession::StudioSession(const Scenario& initial)
    : settings_(initial), base_(load_scenario_model(initial)), sim_(&mpc_planner_) {
  if (const std::string problem = check_scenario(initial); !problem.empty())
    throw ScenarioError("settings: " + problem);
  rebuild_plant();
  plan_dirty_ = true;
  replan();
}

StudioSession::~StudioSession() = default;

std::string StudioSession::model_path() const {
  return settings_.model.empty() ? default_model_path() : settings_.model;
}

void StudioSession::rebuild_plant() {
  plant_.reset(mj_copyModel(nullptr, base_.get()));
  if (!settings_.run.plant.empty())
    write_plant_parameters(simulated_plant(read_plant_parameters(plant_.get()), settings_.run),
                           plant_.get());
  ++plant_generation_;
}

bool StudioSession::apply(const Scenario& next) { return apply_with_model(next, nullptr); }

bool StudioSession::apply_with_model(const Scenario& next, ModelPtr loaded) {
  if (const std::string problem = check_scenario(next); !problem.empty()) {
    error_ = "settings not applied: " + problem;
    return false;
  }
  if (!loaded && next.model != settings_.model) {
    try {
      loaded = load_scenario_model(next);
    } catch (const std::exception& e) {
      error_ = std::string("model not loaded: ") + e.what();
      return false;
    }
  }
  const Scenario previous = settings_;
  settings_ = next;
  const bool new_model = static_cast<bool>(loaded);
  if (new_model) {
    base_ = std::move(loaded);
    ++model_generation_;
  }
  if (new_model || !same_plant(previous.run, next.run)) rebuild_plant();
  if (new_model || !same_plan_settings(previous, next, options_)) {
    const auto now = std::chrono::steady_clock::now();
    changing_fast_ = now - last_plan_change_ < kPlanRest;
    last_plan_change_ = now;
    plan_dirty_ = true;
    comparison_.clear();
  }
  if (new_model || !same_trial(previous.run, next.run)) trial_dirty_ = true;
  return true;
}

bool StudioSession::load_settings(const std::string& path) {
  try {
    const Scenario loaded = load_scenario(path);
    if (!apply(loaded)) {
      error_ = "settings " + path + " not loaded: " + error_;
      return false;
    }
  } catch (const std::exception& e) {
    error_ = std::string("settings not loaded: ") + e.what();
    return false;
  }
  set_message("loaded settings " + absolute_path(path));
  return true;
}

bool StudioSession::save_settings(const std::string& path) {
  try {
    save_scenario(settings_, path);
  } catch (const std::exception& e) {
    error_ = std::string("settings not saved: ") + e.what();
    return false;
  }
  set_message("saved settings " + absolute_path(path));
  return true;
}

bool StudioSession::open_model(const std::string& path) {
  ModelPtr loaded;
  try {
    loaded = load_ankle_model(path);
  } catch (const std::exception& e) {
    error_ = std::string("model not loaded (the current one stays): ") + e.what();
    return false;
  }
  Scenario next = settings_;
  next.model = path;
  if (!apply_with_model(next, std::move(loaded))) return false;
  set_message("opened model " + absolute_path(path));
  return true;
}

bool StudioSession::export_trial_csv(const std::string& path) {
  if (!sim_.started() || sim_.history().empty()) {
    error_ = "trial not exported: nothing has run yet";
    return false;
  }
  std::vector<TrajectoryRow> rows;
  rows.reserve(sim_.history().size());
  for (const ExecutedStep& s : sim_.history()) rows.push_back({s.t, s.x, s.u, s.torques, s.disturbance});
  try {
    write_file_atomically(path, trajectory_csv(rows, true));
  } catch (const std::exception& e) {
    error_ = std::string("trial not exported: ") + e.what();
    return false;
  }
  set_message("wrote " + absolute_path(path) + " (" + std::to_string(rows.size()) + " steps of the trial)");
  return true;
}

void StudioSession::set_planner_options(const PlannerOptions& options) {
  const PlannerOptions previous = options_;
  options_ = options;
  const bool plan_changes = previous.escape != options.escape ||
                            previous.max_iterations != options.max_iterations ||
                            (previous.plan_with_plant != options.plan_with_plant &&
                             !settings_.run.plant.empty());
  if (plan_changes) {
    plan_dirty_ = true;
    comparison_.clear();
  }
}

std::uint64_t StudioSession::preview() {
  PlannerOptions quick = options_;
  quick.escape = false;
  const ModelPtr planner = planner_model(base_.get(), settings_, options_);
  submitted_ = main_planner_.submit(make_plan_request(settings_, planner.get(), quick));
  requested_settings_[submitted_] = settings_;
  plan_dirty_ = false;
  full_search_due_ = options_.escape;
  return submitted_;
}

std::uint64_t StudioSession::replan() {
  full_search_due_ = false;
  const ModelPtr planner = planner_model(base_.get(), settings_, options_);
  submitted_ = main_planner_.submit(make_plan_request(settings_, planner.get(), options_));
  requested_settings_[submitted_] = settings_;
  // Keep the settings of the adopted plan and of requests that may still answer.
  const std::uint64_t keep_from = adopted_ ? adopted_->request_id : 0;
  std::erase_if(requested_settings_, [&](const auto& entry) { return entry.first < keep_from; });
  plan_dirty_ = false;
  return submitted_;
}

// Pending until the final answer: an anytime plan of the newest request is shown but
// the search behind it goes on.
bool StudioSession::plan_pending() const {
  const std::uint64_t answered = adopted_ ? adopted_->request_id : 0;
  return submitted_ > answered || (adopted_ && !adopted_->final) || full_search_due_;
}

const Scenario* StudioSession::plan_settings() const {
  if (!adopted_) return nullptr;
  const auto it = requested_settings_.find(adopted_->request_id);
  return it == requested_settings_.end() ? nullptr : &it->second;
}

void StudioSession::compare() {
  const ModelPtr planner = planner_model(base_.get(), settings_, options_);
  comparison_.start(settings_, planner.get(), options_);
}

void StudioSession::set_overlay_sets(bool on) {
  overlay_sets = on;
  if (on && !comparison_.requested()) compare();
  if (!on) comparison_.clear();
}

void StudioSession::start_trial() {
  try {
    sim_.start(trial_setup(settings_.run, plant_.get(), adopted_));
  } catch (const std::exception& e) {
    error_ = std::string("the plan cannot be run: ") + e.what();
  }
}

void StudioSession::poll() {
  if (options_.auto_replan) {
    if (plan_dirty_ && changing_fast_) preview();
    else if (plan_dirty_) replan();
    else if (full_search_due_ && std::chrono::steady_clock::now() - last_plan_change_ >= kPlanRest) replan();
  }
  if (overlay_sets && !comparison_.requested()) compare();
  if (compare_continuously && (!comparison_.requested() || comparison_.complete())) {
    if (comparison_.complete()) ++comparison_rounds_;
    compare();
  }
  std::shared_ptr<const PublishedPlan> newest = main_planner_.latest();
  const std::uint64_t adopted_id = adopted_ ? adopted_->request_id : 0;
  // A newer request's plan, or a refinement (anytime) of the adopted request's.
  if (newest && (newest->request_id > adopted_id || (newest->request_id == adopted_id && newest != adopted_))) {
    adopted_ = std::move(newest);
    start_trial();
    trial_dirty_ = false;
  } else if (trial_dirty_ && adopted_) {
    start_trial();
    trial_dirty_ = false;
  }
}

void StudioSession::frame(double wall_seconds) {
  poll();
  if (!sim_.started() || paused) return;
  sim_.advance(wall_seconds * speed, kMaxStepsPerFrame);
  if (loop && sim_.time() >= settings_.run.duration_s - 1e-9) sim_.restart();
}

int StudioSession::lockstep(int max_steps) {
  poll();
  return sim_.advance_lockstep(max_steps);
}

void StudioSession::reset() { sim_.restart(); }

void StudioSession::step_once() {
  poll();
  sim_.advance(sim_.dt(), 1);
}

void StudioSession::wait_for_planners(std::chrono::milliseconds timeout) const {
  if (plan_pending()) {
    main_planner_.wait_for(submitted_, timeout);
  } else if (const auto id = sim_.waiting_for()) {
    mpc_planner_.wait_for(*id, timeout);
  } else {
    std::this_thread::sleep_for(std::min(timeout, std::chrono::milliseconds(5)));
  }
}

}  // namespace has::studio
