// The default plan: plan_best with the default EscapeOptions (continuation through the
// smoothed slack flag, the co-contraction start, the other actuator sets' plans as warm
// starts) on the paper's grid.
#include <limits>

#include "bench/bench_common.h"
#include "ankle/best_optimum.h"

namespace has::bench {
namespace {

// unshared: no solve offers work to an idle worker (IlqgOptions::pool_min_rollout_ms
// past any rollout), for what the sharing is worth on a whole plan; the plan is the same.
void BM_Plan(benchmark::State& state, Backend b, int which, ActuatorSet set, bool unshared) {
  auto dynamics = make_dynamics(b);
  const OptimalControlProblem problem = paper_problem(which, set);
  EscapeOptions options;
  if (unshared) options.ilqg.pool_min_rollout_ms = std::numeric_limits<double>::infinity();
  auto calls = std::make_shared<CallCounts>();
  plan_best(CountingDynamics(make_dynamics(b), calls), problem, SlackLaw::kHard, plant().slack_width,
            options);  // untimed: the work a plan does, sibling plans included
  double starts = 0, start_iterations = 0, best_iterations = 0, cost = 0;
  for (auto _ : state) {
    const PlanResult r = plan_best(*dynamics, problem, SlackLaw::kHard, plant().slack_width, options);
    starts += static_cast<double>(r.starts.size());
    for (const StartReport& s : r.starts) start_iterations += s.iterations;
    best_iterations += r.best.iterations;
    cost = r.best.cost;
    benchmark::DoNotOptimize(r.best.cost);
  }
  using benchmark::Counter;
  state.counters["starts"] = Counter(starts, Counter::kAvgIterations);
  // ILQG iterations of this set's own starts (all continuation stages); the sibling
  // plans behind the cross warm starts are not counted here but are in the time.
  state.counters["iterations"] = Counter(start_iterations, Counter::kAvgIterations);
  state.counters["best_iters"] = Counter(best_iterations, Counter::kAvgIterations);
  state.counters["cost"] = cost;
  report_work(state, *calls);
}

const bool registered = [] {
  for_each_problem([](Backend b, int which, ActuatorSet set, const std::string& suffix) {
    auto* bm = add("BM_Plan/" + suffix, BM_Plan, b, which, set, false)->Unit(benchmark::kMillisecond);
    // The MuJoCo plans take seconds each: one run each (deterministic work).
    if (b == Backend::kMujoco) {
      bm->Iterations(1);
      add("BM_Plan/unshared/" + suffix, BM_Plan, b, which, set, true)->Unit(benchmark::kMillisecond)->Iterations(1);
    }
  });
  return true;
}();

}  // namespace
}  // namespace has::bench
