// The studio's plant, stepped incrementally: one control step of the MuJoCo ankle at a
// time, driven by the newest plan, so the render loop can advance it by the wall time
// of a frame (times the speed) and draw it in between.
//
// A trial starts from the main plan's x0 and applies, per the run mode,
//   open loop  u_k of the main plan (its last control held past the horizon);
//   feedback   the policy u_k + L_k (x - x_k) (its last gain past the horizon);
//   MPC        the policy of the newest receding-horizon plan: every `replan_every`
//              steps a PlanRequest from the current state goes to the MPC planner
//              thread, warm-started with the current plan shifted to now
//              (escape.enabled = false), exactly as sim/closed_loop.cpp re-plans.
// The same rules as run_closed_loop (disturbance, hold past the horizon, MPC horizon),
// so a lockstep trial reproduces run_closed_loop step for step (tests/studio).
//
// Two ways to advance:
//  - advance(): real time; MPC uses whatever plan the planner has published and never
//    waits for it. A new request is posted only once the previous one is answered: a
//    latest-wins planner cancels the solve in progress on every submit, so posting
//    faster than it solves would starve it of answers.
//  - advance_lockstep(): deterministic; a step at which MPC re-plans is not taken until
//    the planner has answered (the caller keeps drawing frames meanwhile), so every
//    re-plan is used from the step it was made for.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <mujoco/mujoco.h>

#include "ankle/planner_thread.h"
#include "model/ankle_model.h"
#include "scenario/run_settings.h"
#include "sim/closed_loop.h"

namespace has::studio {

struct TrialSetup {
  // The simulated plant: copied (with its timestep set to the plan's dt) at start().
  const mjModel* plant = nullptr;
  std::shared_ptr<const PublishedPlan> plan;  // the main plan, from x0
  RunMode mode = RunMode::kFeedback;
  int replan_every = 1;
  Disturbance disturbance;
  // MPC: horizon and solver settings, as in ClosedLoopSettings.
  double mpc_min_horizon_s = ClosedLoopSettings{}.mpc_min_horizon_s;
  IlqgOptions mpc_ilqg = ClosedLoopSettings{}.mpc_ilqg;
};

// A trial of the scenario's run settings (mode, MPC re-plan rate, disturbance) on `plant`.
TrialSetup trial_setup(const RunSettings& run, const mjModel* plant,
                       std::shared_ptr<const PublishedPlan> plan);

struct MpcStats {
  int replans = 0;              // MPC plans adopted this trial
  int requests = 0;             // MPC requests posted this trial
  double last_solve_ms = 0.0;
  double mean_solve_ms = 0.0;
  double max_solve_ms = 0.0;
};

class LiveSimulation {
 public:
  // MPC requests go to `mpc_planner`, which must outlive this object and serve no one else.
  explicit LiveSimulation(PlannerThread* mpc_planner);
  LiveSimulation(const LiveSimulation&) = delete;
  LiveSimulation& operator=(const LiveSimulation&) = delete;

  // A new trial from setup.plan's x0 (throws std::invalid_argument without a plan or plant).
  void start(TrialSetup setup);
  void restart();  // the same trial from x0 again
  bool started() const { return static_cast<bool>(data_); }

  // Real time: `seconds` of simulated time in whole control steps (the remainder carries
  // over to the next call), at most max_steps. Returns the steps taken. Never waits.
  int advance(double seconds, int max_steps);
  // Deterministic: up to max_steps steps, stopping before a step whose MPC re-plan is
  // not answered yet. Returns the steps taken.
  int advance_lockstep(int max_steps);
  // The MPC request a lockstep trial is waiting for, if any.
  std::optional<std::uint64_t> waiting_for() const;

  // A joint torque added from now for `seconds` (a scripted push, like a Ctrl-drag).
  void push(double torque, double seconds);
  // The viewer's mouse perturbation (a copy), applied with mjv_applyPerturbForce before
  // every step while it is active on a body; nullopt: none.
  void set_perturbation(const std::optional<mjvPerturb>& pert) { perturb_ = pert; }

  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  mjData* data() { return data_.get(); }
  double dt() const { return dt_; }
  int step_index() const { return k_; }
  double time() const { return k_ * dt_; }
  State state() const;
  const TrialSetup& setup() const { return setup_; }
  // The most recent steps, oldest first: at most kHistoryCap. When full, the older half
  // is dropped, so a trial of any length keeps memory bounded (an hour of MPC at
  // dt 0.01 would otherwise keep 40 MB; bench_soak measures it) and appending stays
  // O(1) amortised. Plots and the CSV export show what is kept.
  static constexpr std::size_t kHistoryCap = 60000;  // 10 simulated minutes at dt 0.01
  const std::vector<ExecutedStep>& history() const { return history_; }

  // The plan now being applied and the trial step of its first control: the main plan
  // at 0, or the newest adopted MPC plan at the step it was requested for.
  const Trajectory& active_plan() const { return *active_; }
  int active_offset() const { return active_offset_; }
  const MpcStats& mpc_stats() const { return mpc_; }

 private:
  Control control(const State& x);
  bool mpc_due() const;
  void post_mpc_request(const State& x);
  void adopt_answer();
  void take_step();

  PlannerThread* planner_;
  TrialSetup setup_;
  ModelPtr model_;
  DataPtr data_;
  PlantParameters simulated_;
  ControlBounds box_;
  double dt_ = 0.01;
  int k_ = 0;
  double carry_ = 0.0;  // simulated time owed by advance() to the next call
  std::vector<ExecutedStep> history_;

  const Trajectory* active_ = nullptr;             // main plan or mpc_plan_->...
  std::shared_ptr<const PublishedPlan> mpc_plan_;  // keeps the adopted MPC plan alive
  int active_offset_ = 0;
  int last_request_step_ = -1;                     // trial step of the newest request
  std::optional<std::uint64_t> pending_;           // its id, until answered
  MpcStats mpc_;

  double push_torque_ = 0.0;
  int push_until_ = -1;  // trial step at which the push ends
  std::optional<mjvPerturb> perturb_;
};

}  // namespace has::studio
