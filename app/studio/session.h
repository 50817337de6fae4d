// The studio without its window: the settings (a Scenario, the same schema as the
// scenario files), the loaded model, the planner threads, the newest plan and the live
// simulation running it. The panel, the keys and the session script all act through
// this class, so everything they can do is testable without a display.
//
// Changing a setting never blocks: a change the planner reads marks the plan stale and
// (with auto re-plan) posts a request at the next poll(); a change of how the plan is run
// (mode, MPC rate, disturbance, the simulated plant) restarts the trial with the current
// plan. A new plan, when the planner publishes it, restarts the trial from its x0.
//
// Every operation that can fail on user input (a settings file, an MJCF, a value) either
// succeeds or leaves the session exactly as it was and records the message in error().
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "app/studio/comparison.h"
#include "app/studio/live_simulation.h"
#include "app/studio/plan_request.h"
#include "ankle/planner_thread.h"
#include "model/ankle_model.h"
#include "scenario/scenario.h"

namespace has::studio {

// The simulation speed's range (simulated seconds per wall second): the speed slider,
// the +/- keys and the script's `speed` all keep to it.
inline constexpr double kMinSpeed = 1.0 / 32.0, kMaxSpeed = 8.0;
// Planning settings that change less than this apart are being dragged (see preview()).
inline constexpr std::chrono::milliseconds kPlanRest{250};

// `path` made absolute (the messages name the file written or read in full).
std::string absolute_path(const std::string& path);

class StudioSession {
 public:
  // Loads the settings' model (throws ModelError if it cannot: there is nothing to show
  // then) and posts the first plan request.
  explicit StudioSession(const Scenario& initial);
  ~StudioSession();
  StudioSession(const StudioSession&) = delete;
  StudioSession& operator=(const StudioSession&) = delete;

  // --- settings -------------------------------------------------------------------
  const Scenario& settings() const { return settings_; }
  // Validates (check_scenario; a changed "model" is loaded); false and error() on failure.
  bool apply(const Scenario& next);
  bool load_settings(const std::string& path);
  bool save_settings(const std::string& path);
  // The trial so far as CSV (app/trajectory_csv.h, the columns of `record`'s: t, the
  // state, the control applied, the torques, the disturbance); false and error() when
  // there is no trial yet or the file cannot be written.
  bool export_trial_csv(const std::string& path);
  // Another MJCF (the panel's path field, drag and drop, the script's `model`).
  bool open_model(const std::string& path);
  const PlannerOptions& planner_options() const { return options_; }
  void set_planner_options(const PlannerOptions& options);

  // The MJCF the settings name, as loaded; its generation changes with every new file
  // (the view rebuilds its GPU resources then) and the plant's with every new override.
  const mjModel* model() const { return base_.get(); }
  std::string model_path() const;
  const mjModel* plant_model() const { return plant_.get(); }
  int model_generation() const { return model_generation_; }
  int plant_generation() const { return plant_generation_; }

  // --- planning -------------------------------------------------------------------
  std::uint64_t replan();              // posts the main request now; returns its id
  // Auto re-plan, adopting a newly published plan, restarting a changed trial. Cheap;
  // the render loop calls it every frame. Never waits.
  void poll();
  bool plan_stale() const { return plan_dirty_; }      // settings changed since the request
  bool plan_pending() const;                             // the newest request is not answered yet,
                                                         // or only its preview is
  // What the main planner's solve in progress is doing (start, iteration, cost, the
  // cost of each accepted iteration), and a stop that keeps its best plan so far.
  PlannerProgress planner_progress() const { return main_planner_.progress(); }
  void cancel_plan() { main_planner_.cancel(); }
  std::uint64_t submitted_id() const { return submitted_; }
  std::shared_ptr<const PublishedPlan> plan() const { return adopted_; }
  // The settings the adopted plan was requested with.
  const Scenario* plan_settings() const;
  Comparison& comparison() { return comparison_; }
  const Comparison& comparison() const { return comparison_; }
  void compare();  // the three actuator sets for the current start
  // The overlay of the three sets: on, they are planned now and again after every
  // change that clears them (a new task), so the overlay never goes stale; off clears it.
  bool overlay_sets = false;
  void set_overlay_sets(bool on);
  // Re-post the comparison whenever it completes (keeps three planner threads busy: the
  // load under which the render loop's frame rate is measured); counts the rounds.
  bool compare_continuously = false;
  int comparison_rounds() const { return comparison_rounds_; }
  // For drivers without a render loop (headless, tests): blocks up to `timeout` for
  // whatever the session is waiting on (main plan, MPC answer, comparison).
  void wait_for_planners(std::chrono::milliseconds timeout) const;

  // --- the run --------------------------------------------------------------------
  LiveSimulation& sim() { return sim_; }
  const LiveSimulation& sim() const { return sim_; }
  // One frame of real time: poll(), then (unless paused) the simulation advances by
  // wall_seconds * speed; with loop on, a trial restarts after the run's duration_s.
  void frame(double wall_seconds);
  // Deterministic steps (the script's `run`): poll(), then advance_lockstep.
  int lockstep(int max_steps);
  void reset();                        // the trial from x0 again
  void step_once();                    // one control step (while paused)
  bool paused = false;
  bool loop = true;
  double speed = 1.0;                  // simulated seconds per wall second
  void set_speed(double v);            // clamped to [kMinSpeed, kMaxSpeed]
  void faster() { set_speed(speed * 2.0); }
  void slower() { set_speed(speed / 2.0); }

  // --- messages -------------------------------------------------------------------
  const std::string& error() const { return error_; }
  const std::string& message() const { return message_; }
  void set_error(const std::string& text) { error_ = text; }
  // The newest wins: a message (a success) replaces the error shown before it.
  void set_message(const std::string& text) {
    message_ = text;
    error_.clear();
  }
  void clear_error() { error_.clear(); }

 private:
  bool apply_with_model(const Scenario& next, ModelPtr loaded);
  void rebuild_plant();
  void start_trial();

  Scenario settings_;
  PlannerOptions options_;
  ModelPtr base_;
  ModelPtr plant_;
  int model_generation_ = 0, plant_generation_ = 0;

  // The threads outlive the simulation and the plans that use them.
  PlannerThread main_planner_;
  PlannerThread mpc_planner_;
  Comparison comparison_;
  LiveSimulation sim_;

  std::uint64_t submitted_ = 0;
  std::map<std::uint64_t, Scenario> requested_settings_;  // by request id, pruned
  std::shared_ptr<const PublishedPlan> adopted_;
  int comparison_rounds_ = 0;
  bool plan_dirty_ = false;
  bool trial_dirty_ = false;
  // While planning settings change faster than kPlanRest apart (a slider dragged), each
  // change gets a quick single-start preview; the full search follows once they rest.
  std::uint64_t preview();
  std::chrono::steady_clock::time_point last_plan_change_{};
  bool changing_fast_ = false;
  bool full_search_due_ = false;

  std::string error_, message_;
};

}  // namespace has::studio
