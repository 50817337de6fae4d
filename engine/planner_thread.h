// The planner on its own thread (after MuJoCo MPC's agent/planner split): callers post
// requests, the thread solves them, and the newest result is published whole.
//
//  - Latest wins: a request replaces one still waiting, and a solve in progress is
//    cancelled (it stops at its next ILQG iteration) when a newer request arrives.
//  - Anytime: while plan_best searches, each better plan it finds is published at once
//    (final = false): the first start's plan within milliseconds, then the
//    refinements; the finished search is published with final = true. A request that
//    is superseded or cancelled therefore still leaves its best plan so far.
//  - Publication is a guarded swap of a shared_ptr to an immutable plan: a reader holds
//    the mutex only to copy the pointer, so it never sees a half-written plan and never
//    waits for the solver.
//  - progress() tells what the solve in progress is doing (start, iteration, cost and
//    the cost of every accepted iteration so far), for a live panel; cancel() stops it.
//  - The solves run on a ThreadPool shared with other planners (ThreadPool::shared()
//    unless one is given); the thread itself only waits for them and publishes.
//  - The destructor (or stop()) cancels the solve in progress and joins promptly.
//  - What a request is and how it is solved belongs to the plant: a Request type (for
//    the ankle, ankle/planner_thread.h) whose solve(hooks, cancel) runs the search. The
//    definitions are in engine/planner_thread_impl.h, instantiated by the plant's adapter.
#pragma once

#include <atomic>
#include <chrono>
#include <concepts>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "engine/plan_result.h"
#include "engine/thread_pool.h"

namespace has::engine {

// A request the planner thread can solve: a copyable value whose solve() runs the
// search on the hooks' pool, stopping at the next iteration once `cancel` is set.
template <class R, int NX, int NU>
concept PlanRequestFor = std::copyable<R> &&
    requires(const R& request, const PlanHooks<NX, NU>& hooks, const std::atomic<bool>* cancel) {
      { request.solve(hooks, cancel) } -> std::same_as<PlanResult<NX, NU>>;
    };

template <class Request, int NX, int NU>
struct PublishedPlan {
  std::uint64_t request_id = 0;  // the id submit() returned for the request it answers
  bool final = true;             // false: the best so far of a search still running (or
                                 // stopped early by a newer request or cancel())
  Request request;
  PlanResult<NX, NU> result;
};

// What the solve in progress is doing, copied out for a reader.
struct PlannerProgress {
  std::uint64_t request_id = 0;       // 0: idle
  bool busy = false;
  std::string start;                  // the start whose iteration came last
  int iteration = 0;                  // that start's iterations so far
  double cost = 0.0;                  // its cost after that iteration
  double elapsed_ms = 0.0;            // since the solve began
  std::vector<double> cost_history;   // every accepted iteration's cost, all starts, in order
};

template <int NX, int NU, PlanRequestFor<NX, NU> Request>
class PlannerThread {
 public:
  using Published = PublishedPlan<Request, NX, NU>;

  explicit PlannerThread(ThreadPool* pool = nullptr);  // null: ThreadPool::shared()
  ~PlannerThread();
  PlannerThread(const PlannerThread&) = delete;
  PlannerThread& operator=(const PlannerThread&) = delete;

  // Posts a request; returns its id (increasing from 1). Never blocks on a solve.
  std::uint64_t submit(Request request);

  // The newest published plan, or null before the first. Never blocks on a solve.
  std::shared_ptr<const Published> latest() const;

  // Blocks until the final plan answering request `id`, or a plan of a newer request,
  // is published, or the timeout passes; returns that plan or null. For scripts and
  // tests, not for a render loop.
  std::shared_ptr<const Published> wait_for(std::uint64_t id, std::chrono::milliseconds timeout) const;

  // Stops the solve in progress (its best plan so far stays published) and drops a
  // request still waiting. Never blocks on a solve.
  void cancel();

  PlannerProgress progress() const;

  // Ids of requests that were superseded before or during their solve.
  std::uint64_t superseded_count() const;

  void stop();

 private:
  void run();
  void solve(std::uint64_t id, const Request& request);
  void publish(std::uint64_t id, const Request& request, const PlanResult<NX, NU>& result, bool final);
  void note_progress(const std::string& start, int iteration, double cost);

  ThreadPool* pool_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::optional<std::pair<std::uint64_t, Request>> pending_;
  std::shared_ptr<const Published> published_;
  std::uint64_t next_id_ = 1;
  std::uint64_t superseded_ = 0;
  bool stopping_ = false;
  std::atomic<bool> cancel_{false};
  mutable std::mutex progress_mutex_;  // guards progress_ only, never held with mutex_
  PlannerProgress progress_;
  std::chrono::steady_clock::time_point solve_start_;
  std::thread thread_;
};

}  // namespace has::engine
