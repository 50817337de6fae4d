// The engine's planner thread (engine/planner_thread.h) for the ankle: a request is the
// ankle's problem, a dynamics prototype, the slack law and the search's options; its
// solve() is plan_best, or one warm-started ILQG for MPC.
#pragma once

#include <atomic>
#include <memory>
#include <vector>

#include "ankle/best_optimum.h"
#include "ankle/dynamics_model.h"
#include "ankle/problem.h"
#include "engine/planner_thread.h"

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

  // plan_best with the hooks (or the single warm solve), stopping once `cancel` is set.
  PlanResult solve(const PlanHooks& hooks, const std::atomic<bool>* cancel) const;
};

using PlannerThread = engine::PlannerThread<kStateDim, kControlDim, PlanRequest>;
using PublishedPlan = PlannerThread::Published;
using engine::PlannerProgress;

}  // namespace has

namespace has::engine {
extern template class PlannerThread<kStateDim, kControlDim, has::PlanRequest>;
}  // namespace has::engine
