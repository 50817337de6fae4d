// The definitions of engine/planner_thread.h (templates). Included once per plant, by
// the translation unit that instantiates PlannerThread for its Request.
#pragma once

#include "engine/planner_thread.h"

namespace has::engine {

template <int NX, int NU, PlanRequestFor<NX, NU> Request>
PlannerThread<NX, NU, Request>::PlannerThread(ThreadPool* pool)
    : pool_(pool ? pool : &ThreadPool::shared()), thread_([this] { run(); }) {}

template <int NX, int NU, PlanRequestFor<NX, NU> Request>
PlannerThread<NX, NU, Request>::~PlannerThread() { stop(); }

template <int NX, int NU, PlanRequestFor<NX, NU> Request>
std::uint64_t PlannerThread<NX, NU, Request>::submit(Request request) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::uint64_t id = next_id_++;
  if (pending_) ++superseded_;
  pending_.emplace(id, std::move(request));
  cancel_.store(true);  // a solve in progress answers an older request: stop it
  changed_.notify_all();
  return id;
}

template <int NX, int NU, PlanRequestFor<NX, NU> Request>
auto PlannerThread<NX, NU, Request>::latest() const -> std::shared_ptr<const Published> {
  std::lock_guard<std::mutex> lock(mutex_);
  return published_;
}

template <int NX, int NU, PlanRequestFor<NX, NU> Request>
auto PlannerThread<NX, NU, Request>::wait_for(std::uint64_t id, std::chrono::milliseconds timeout) const
    -> std::shared_ptr<const Published> {
  std::unique_lock<std::mutex> lock(mutex_);
  const bool answered = changed_.wait_for(lock, timeout, [&] {
    return published_ && (published_->request_id > id || (published_->request_id == id && published_->final));
  });
  return answered ? published_ : nullptr;
}

template <int NX, int NU, PlanRequestFor<NX, NU> Request>
void PlannerThread<NX, NU, Request>::cancel() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (pending_) ++superseded_;
  pending_.reset();
  cancel_.store(true);
}

template <int NX, int NU, PlanRequestFor<NX, NU> Request>
PlannerProgress PlannerThread<NX, NU, Request>::progress() const {
  std::lock_guard<std::mutex> lock(progress_mutex_);
  PlannerProgress copy = progress_;
  if (copy.busy) {
    copy.elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - solve_start_).count();
  }
  return copy;
}

template <int NX, int NU, PlanRequestFor<NX, NU> Request>
std::uint64_t PlannerThread<NX, NU, Request>::superseded_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return superseded_;
}

template <int NX, int NU, PlanRequestFor<NX, NU> Request>
void PlannerThread<NX, NU, Request>::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    cancel_.store(true);
    changed_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
}

template <int NX, int NU, PlanRequestFor<NX, NU> Request>
void PlannerThread<NX, NU, Request>::run() {
  for (;;) {
    std::pair<std::uint64_t, Request> job;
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

template <int NX, int NU, PlanRequestFor<NX, NU> Request>
void PlannerThread<NX, NU, Request>::publish(std::uint64_t id, const Request& request,
                                            const PlanResult<NX, NU>& result, bool final) {
  auto plan = std::make_shared<Published>();
  plan->request_id = id;
  plan->final = final;
  plan->request = request;
  plan->result = result;
  std::lock_guard<std::mutex> lock(mutex_);
  published_ = std::move(plan);
  changed_.notify_all();
}

template <int NX, int NU, PlanRequestFor<NX, NU> Request>
void PlannerThread<NX, NU, Request>::note_progress(const std::string& start, int iteration, double cost) {
  std::lock_guard<std::mutex> lock(progress_mutex_);
  progress_.start = start;
  progress_.iteration = iteration;
  progress_.cost = cost;
  progress_.cost_history.push_back(cost);
}

// Publishes each improvement as it comes; the last one again as final unless the
// solve was stopped, in which case the best so far stays published as it was.
template <int NX, int NU, PlanRequestFor<NX, NU> Request>
void PlannerThread<NX, NU, Request>::solve(std::uint64_t id, const Request& request) {
  PlanHooks<NX, NU> hooks;
  hooks.pool = pool_;
  hooks.on_improvement = [&](const PlanResult<NX, NU>& so_far) { publish(id, request, so_far, false); };
  hooks.on_progress = [this](const std::string& start, int iteration, double cost) {
    note_progress(start, iteration, cost);
  };
  const PlanResult<NX, NU> result = request.solve(hooks, &cancel_);
  if (result.cancelled) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++superseded_;
    changed_.notify_all();
    return;
  }
  publish(id, request, result, true);
}

}  // namespace has::engine
