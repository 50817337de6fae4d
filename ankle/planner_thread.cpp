#include "ankle/planner_thread.h"

#include "engine/planner_thread_impl.h"

namespace has {

PlanResult PlanRequest::solve(const PlanHooks& hooks, const std::atomic<bool>* cancel) const {
  EscapeOptions options = escape;
  options.ilqg.cancel = cancel;
  if (options.enabled || warm_start.empty()) {
    return plan_best(*dynamics, problem, slack, slack_width, options, hooks);
  }
  if (!options.ilqg.pool) options.ilqg.pool = &hooks.pool_to_use();
  std::unique_ptr<DynamicsModel> copy = dynamics->clone_model();
  copy->set_slack(slack, slack_width);
  // The MPC re-plans of a planner thread, one after another: the solver's vectors are
  // kept from one to the next (one workspace per thread, so none is shared).
  thread_local IlqgWorkspace workspace;
  IlqgResult r = solve_ilqg(*copy, problem, warm_start, options.ilqg, &workspace);
  PlanResult result;
  result.total_ms = r.solve_ms;
  result.best_start = "warm start";
  result.starts.push_back({"warm start", r.cost, r.iterations, r.termination, {}, {}});
  result.cancelled = r.termination == IlqgTermination::kCancelled;
  result.budget_exhausted = r.termination == IlqgTermination::kTimeBudget;
  result.best = std::move(r);
  return result;
}

}  // namespace has

namespace has::engine {
template class PlannerThread<kStateDim, kControlDim, has::PlanRequest>;
}  // namespace has::engine
