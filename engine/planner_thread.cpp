#include "engine/planner_thread.h"

namespace has {

PlannerThread::PlannerThread(ThreadPool* pool)
    : pool_(pool ? pool : &ThreadPool::shared()), thread_([this] { run(); }) {}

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
    return published_ && (published_->request_id > id || (published_->request_id == id && published_->final));
  });
  return answered ? published_ : nullptr;
}

void PlannerThread::cancel() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (pending_) ++superseded_;
  pending_.reset();
  cancel_.store(true);
}

PlannerProgress PlannerThread::progress() const {
  std::lock_guard<std::mutex> lock(progress_mutex_);
  PlannerProgress copy = progress_;
  if (copy.busy) {
    copy.elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - solve_start_).count();
  }
  return copy;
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
    {
      std::lock_guard<std::mutex> lock(progress_mutex_);
      progress_ = PlannerProgress{};
      progress_.request_id = job.first;
      progress_.busy = true;
      solve_start_ = std::chrono::steady_clock::now();
    }
    solve(job.first, job.second);
    std::lock_guard<std::mutex> lock(progress_mutex_);
    progress_.busy = false;
  }
}

void PlannerThread::publish(std::uint64_t id, const PlanRequest& request, const PlanResult& result,
                            bool final) {
  auto plan = std::make_shared<PublishedPlan>();
  plan->request_id = id;
  plan->final = final;
  plan->request = request;
  plan->result = result;
  std::lock_guard<std::mutex> lock(mutex_);
  published_ = std::move(plan);
  changed_.notify_all();
}

void PlannerThread::note_progress(const std::string& start, int iteration, double cost) {
  std::lock_guard<std::mutex> lock(progress_mutex_);
  progress_.start = start;
  progress_.iteration = iteration;
  progress_.cost = cost;
  progress_.cost_history.push_back(cost);
}

// Publishes each improvement as it comes; the last one again as final unless the
// solve was stopped, in which case the best so far stays published as it was.
void PlannerThread::solve(std::uint64_t id, const PlanRequest& request) {
  EscapeOptions escape = request.escape;
  escape.ilqg.cancel = &cancel_;
  PlanResult result;
  if (!escape.enabled && !request.warm_start.empty()) {
    std::unique_ptr<DynamicsModel> dynamics = request.dynamics->clone();
    dynamics->set_slack(request.slack, request.slack_width);
    IlqgResult r = solve_ilqg(*dynamics, request.problem, request.warm_start, escape.ilqg);
    result.total_ms = r.solve_ms;
    result.best_start = "warm start";
    result.starts.push_back({"warm start", r.cost, r.iterations, r.termination});
    result.cancelled = r.termination == IlqgTermination::kCancelled;
    result.budget_exhausted = r.termination == IlqgTermination::kTimeBudget;
    result.best = std::move(r);
  } else {
    PlanHooks hooks;
    hooks.pool = pool_;
    hooks.on_improvement = [&](const PlanResult& so_far) { publish(id, request, so_far, false); };
    hooks.on_progress = [this](const std::string& start, int iteration, double cost) {
      note_progress(start, iteration, cost);
    };
    result = plan_best(*request.dynamics, request.problem, request.slack, request.slack_width, escape, hooks);
  }
  if (result.cancelled) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++superseded_;
    changed_.notify_all();
    return;
  }
  publish(id, request, result, true);
}

}  // namespace has
