#include "app/studio/live_simulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/control_law.h"

namespace has::studio {
namespace {

bool usable(const Trajectory& plan) {
  if (plan.horizon() == 0 || plan.states.size() != plan.controls.size() + 1 ||
      plan.gains.size() != plan.controls.size())
    return false;
  for (const Control& u : plan.controls)
    if (!u.allFinite()) return false;
  for (const State& x : plan.states)
    if (!x.allFinite()) return false;
  return true;
}

}  // namespace

LiveSimulation::LiveSimulation(PlannerThread* mpc_planner) : planner_(mpc_planner) {}

void LiveSimulation::start(TrialSetup setup) {
  if (!setup.plan || !setup.plant) throw std::invalid_argument("live simulation: no plan or plant");
  if (!usable(setup.plan->result.best.plan))
    throw std::invalid_argument("live simulation: the plan is empty or not finite");
  setup_ = std::move(setup);
  dt_ = setup_.plan->request.dynamics->dt();
  model_.reset(mj_copyModel(nullptr, setup_.plant));
  model_->opt.timestep = dt_;
  simulated_ = read_plant_parameters(model_.get());
  box_ = setup_.plan->request.problem.effective_bounds();
  restart();
}

void LiveSimulation::restart() {
  if (!model_) return;
  data_.reset(mj_makeData(model_.get()));
  write_state(model_.get(), setup_.plan->request.problem.x0, data_.get());
  // Kinematics of the start, for drawing and for the perturbation's reference point;
  // mj_step recomputes all of it, so the trajectory is unaffected.
  mj_forward(model_.get(), data_.get());
  k_ = 0;
  carry_ = 0.0;
  history_.clear();
  active_ = &setup_.plan->result.best.plan;
  active_offset_ = 0;
  mpc_plan_.reset();
  last_request_step_ = -1;
  pending_.reset();
  mpc_ = {};
  push_torque_ = 0.0;
  push_until_ = -1;
}

State LiveSimulation::state() const { return read_state(model_.get(), data_.get()); }

void LiveSimulation::push(double torque, double seconds) {
  push_torque_ = torque;
  push_until_ = k_ + std::max(1, static_cast<int>(std::lround(seconds / dt_)));
}

std::optional<std::uint64_t> LiveSimulation::waiting_for() const { return pending_; }

// The control law of sim/control_law.h, the one run_closed_loop applies.
Control LiveSimulation::control(const State& x) {
  if (setup_.mode != RunMode::kMpc)
    return plan_control(setup_.mode, setup_.plan->result.best.plan, k_, x, box_);
  return mpc_control(*active_, k_ - active_offset_, x, box_);
}

bool LiveSimulation::mpc_due() const {
  return setup_.mode == RunMode::kMpc &&
         (last_request_step_ < 0 || k_ - last_request_step_ >= setup_.replan_every);
}

// Shrinking, then receding horizon from the current state, warm-started with the
// current plan shifted to now (its last control repeated where the new horizon reaches
// further): the re-plan of sim/closed_loop.cpp, posted to the planner thread.
void LiveSimulation::post_mpc_request(const State& x) {
  const PlanRequest& main = setup_.plan->request;
  const int minimum = static_cast<int>(std::lround(setup_.mpc_min_horizon_s / dt_));
  MpcReplan next = mpc_replan(main.problem, *active_, k_, k_ - active_offset_, x, minimum);
  PlanRequest request;
  request.problem = std::move(next.problem);
  request.dynamics = main.dynamics;
  request.slack = main.slack;
  request.slack_width = main.slack_width;
  request.escape.enabled = false;
  // The regularisation of the adopted re-plan carries on (sim/control_law.h).
  const IlqgResult* last = mpc_plan_ ? &mpc_plan_->result.best : nullptr;
  request.escape.ilqg = last ? mpc_replan_options(setup_.mpc_ilqg, last->mu, last->termination) : setup_.mpc_ilqg;
  request.warm_start = std::move(next.warm_start);
  pending_ = planner_->submit(std::move(request));
  last_request_step_ = k_;
  ++mpc_.requests;
}

void LiveSimulation::adopt_answer() {
  if (!pending_) return;
  std::shared_ptr<const PublishedPlan> answer = planner_->latest();
  if (!answer || answer->request_id < *pending_) return;
  pending_.reset();
  // Only this object posts to the planner, so a published plan at or after the pending
  // id answers it. A plan that is not finite is dropped; the current one stays.
  if (!usable(answer->result.best.plan)) return;
  mpc_plan_ = std::move(answer);
  active_ = &mpc_plan_->result.best.plan;
  active_offset_ = last_request_step_;
  const double ms = mpc_plan_->result.best.solve_ms;
  ++mpc_.replans;
  mpc_.last_solve_ms = ms;
  mpc_.mean_solve_ms += (ms - mpc_.mean_solve_ms) / mpc_.replans;
  mpc_.max_solve_ms = std::max(mpc_.max_solve_ms, ms);
}

void LiveSimulation::take_step() {
  mjData* d = data_.get();
  ExecutedStep step;
  step.t = time();
  step.x = state();
  step.u = control(step.x);
  step.torques = joint_torques(simulated_, step.x);
  step.disturbance = setup_.disturbance.torque_at(step.t) + (k_ < push_until_ ? push_torque_ : 0.0);
  for (int j = 0; j < kControlDim; ++j) d->ctrl[j] = step.u[j];
  d->qfrc_applied[0] = step.disturbance;
  mju_zero(d->xfrc_applied, 6 * model_->nbody);
  if (perturb_ && perturb_->active && perturb_->select > 0 && perturb_->select < model_->nbody)
    mjv_applyPerturbForce(model_.get(), d, &*perturb_);
  mj_step(model_.get(), d);
  if (history_.size() >= kHistoryCap) {
    history_.erase(history_.begin(), history_.begin() + static_cast<std::ptrdiff_t>(kHistoryCap / 2));
  }
  history_.push_back(step);
  ++k_;
}

int LiveSimulation::advance(double seconds, int max_steps) {
  if (!started()) return 0;
  carry_ += std::max(0.0, seconds);
  int taken = 0;
  while (carry_ >= dt_ * (1.0 - 1e-9) && taken < max_steps) {
    adopt_answer();
    if (!pending_ && mpc_due()) post_mpc_request(state());
    take_step();
    carry_ -= dt_;
    ++taken;
  }
  // A frame that came too late (or a speed too high) drops the time it could not
  // simulate rather than owing it to the next frames.
  carry_ = std::clamp(carry_, 0.0, dt_);
  return taken;
}

int LiveSimulation::advance_lockstep(int max_steps) {
  if (!started()) return 0;
  int taken = 0;
  while (taken < max_steps) {
    adopt_answer();
    if (pending_) return taken;
    if (mpc_due()) {
      post_mpc_request(state());
      return taken;
    }
    take_step();
    ++taken;
  }
  return taken;
}

TrialSetup trial_setup(const RunSettings& run, const mjModel* plant,
                       std::shared_ptr<const PublishedPlan> plan) {
  TrialSetup setup;
  setup.plant = plant;
  setup.plan = std::move(plan);
  setup.mode = run.mode;
  setup.replan_every = run.replan_every;
  setup.disturbance = run.disturbance;
  return setup;
}

}  // namespace has::studio
