// The planner on its own thread (after MuJoCo MPC's agent/planner split): callers post
// requests, the thread solves them, and the newest result is published whole.
//
//  - Latest wins: a request replaces one still waiting, and a solve in progress is
//    cancelled (it stops at its next ILQG iteration) when a newer request arrives.
//  - Publication is a guarded swap of a shared_ptr to an immutable plan: a reader holds
//    the mutex only to copy the pointer, so it never sees a half-written plan and never
//    waits for the solver. A cancelled solve publishes nothing.
//  - The destructor (or stop()) cancels the solve in progress and joins promptly.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "engine/best_optimum.h"
#include "engine/dynamics_model.h"
#include "engine/problem.h"

namespace has {

struct PlanRequest {
  OptimalControlProblem problem;
  // The plant to plan with; cloned by the planner thread, never written, so the same
  // prototype may be shared by many requests. Its slack law is the requested one.
  std::shared_ptr<const DynamicsModel> dynamics;
  SlackLaw slack = SlackLaw::kHard;
  double slack_width = 0.01;
  EscapeOptions escape;                 // escape.enabled = false for a single warm solve
  std::vector<Control> warm_start;      // used by the single solve when non-empty
};

struct PublishedPlan {
  std::uint64_t request_id = 0;  // the id submit() returned for the request it answers
  PlanRequest request;
  PlanResult result;
};

class PlannerThread {
 public:
  PlannerThread();
  ~PlannerThread();
  PlannerThread(const PlannerThread&) = delete;
  PlannerThread& operator=(const PlannerThread&) = delete;

  // Posts a request; returns its id (increasing from 1). Never blocks on a solve.
  std::uint64_t submit(PlanRequest request);

  // The newest published plan, or null before the first. Never blocks on a solve.
  std::shared_ptr<const PublishedPlan> latest() const;

  // Blocks until a plan answering request `id` or a newer one is published, or the
  // timeout passes; returns that plan or null. For scripts and tests, not for a render loop.
  std::shared_ptr<const PublishedPlan> wait_for(std::uint64_t id, std::chrono::milliseconds timeout) const;

  // Ids of requests that were superseded before or during their solve.
  std::uint64_t superseded_count() const;

  void stop();

 private:
  void run();
  std::shared_ptr<const PublishedPlan> solve(std::uint64_t id, PlanRequest request);

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::optional<std::pair<std::uint64_t, PlanRequest>> pending_;
  std::shared_ptr<const PublishedPlan> published_;
  std::uint64_t next_id_ = 1;
  std::uint64_t superseded_ = 0;
  bool stopping_ = false;
  std::atomic<bool> cancel_{false};
  std::thread thread_;
};

}  // namespace has
