#include "engine/planner_thread.h"

namespace has {

PlannerThread::PlannerThread() : thread_([this] { run(); }) {}

PlannerThread::~PlannerThread() { stop(); }

std::uint64_t PlannerThread::submit(PlanRequest request) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::uint64_t id = next_id_++;
  if (pending_) ++superseded_;
  pending_.emplace(id, std::move(request));
  cancel_.store(true);  // a solve in progress answers an older request: stop it
  changed_.notify_all();
  return id;
}

std::shared_ptr<const PublishedPlan> PlannerThread::latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return published_;
}

std::shared_ptr<const PublishedPlan> PlannerThread::wait_for(std::uint64_t id,
                                                             std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  const bool answered = changed_.wait_for(lock, timeout, [&] {
    return published_ && published_->request_id >= id;
  });
  return answered ? published_ : nullptr;
}

std::uint64_t PlannerThread::superseded_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return superseded_;
}

void PlannerThread::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    cancel_.store(true);
    changed_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
}

void PlannerThread::run() {
  for (;;) {
    std::pair<std::uint64_t, PlanRequest> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return stopping_ || pending_.has_value(); });
      if (stopping_) return;
      job = std::move(*pending_);
      pending_.reset();
      cancel_.store(false);  // under the lock: a newer submit() sets it after this
    }
    std::shared_ptr<const PublishedPlan> plan = solve(job.first, std::move(job.second));
    std::lock_guard<std::mutex> lock(mutex_);
    if (plan) published_ = std::move(plan);
    else ++superseded_;
    changed_.notify_all();
  }
}

// Null when the solve was cancelled by a newer request or by stop().
std::shared_ptr<const PublishedPlan> PlannerThread::solve(std::uint64_t id, PlanRequest request) {
  auto plan = std::make_shared<PublishedPlan>();
  plan->request_id = id;
  EscapeOptions escape = request.escape;
  escape.ilqg.cancel = &cancel_;
  if (!escape.enabled && !request.warm_start.empty()) {
    std::unique_ptr<DynamicsModel> dynamics = request.dynamics->clone();
    dynamics->set_slack(request.slack, request.slack_width);
    IlqgResult r = solve_ilqg(*dynamics, request.problem, request.warm_start, escape.ilqg);
    plan->result.total_ms = r.solve_ms;
    plan->result.best_start = "warm start";
    plan->result.starts.push_back({"warm start", r.cost, r.iterations, r.termination});
    plan->result.cancelled = r.termination == IlqgTermination::kCancelled;
    plan->result.best = std::move(r);
  } else {
    plan->result = plan_best(*request.dynamics, request.problem, request.slack, request.slack_width, escape);
  }
  if (plan->result.cancelled) return nullptr;
  plan->request = std::move(request);
  return plan;
}

}  // namespace has
