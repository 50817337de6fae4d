// ILQG on the paper's problem: one whole solve from zero controls (solve_ilqg, no
// escape from poor optima), and the cost of one iteration.
#include <chrono>

#include "bench/bench_common.h"
#include "engine/thread_pool.h"

namespace has::bench {
namespace {

// One whole solve from zero controls, default IlqgOptions. Counters: per-solve averages
// of the iteration count and the solver's own phase timers; fwd_passes and lin_passes
// count the trajectories rolled out (initial rollout + line-search trials) and
// linearised in one solve.
void BM_Solve(benchmark::State& state, Backend b, int which, ActuatorSet set) {
  auto dynamics = make_dynamics(b);
  const OptimalControlProblem problem = paper_problem(which, set);
  const std::vector<Control> zero = zero_controls();
  auto calls = std::make_shared<CallCounts>();
  CountingDynamics counting(make_dynamics(b), calls);
  solve_ilqg(counting, problem, zero);  // untimed: the work a solve does
  SolveCounters counters;
  for (auto _ : state) {
    const IlqgResult r = solve_ilqg(*dynamics, problem, zero);
    counters.add(r);
    benchmark::DoNotOptimize(r.cost);
  }
  counters.report(state);
  report_work(state, *calls);
}

// The marginal cost of one iteration inside the real solve (manual time):
//   (T(whole solve from zero) - T(same solve with max_iterations = 0)) / iterations.
// The subtracted call is the fixed part of every solve (initial rollout, the final
// linearisation and backward pass that give the returned gains), so what is left is
// the average over the solve's iterations of linearisation + backward pass + line
// search, including backward passes rejected for regularisation and failed line
// searches, exactly as they occur in the paper's problem. `now` is the clock;
// `options` those of both solves (but the iteration cap).
void iteration_differential(benchmark::State& state, Backend b, int which, ActuatorSet set,
                            const IlqgOptions& options, double (*now)()) {
  auto dynamics = make_dynamics(b);
  const OptimalControlProblem problem = paper_problem(which, set);
  const std::vector<Control> zero = zero_controls();
  IlqgOptions fixed_part = options;
  fixed_part.max_iterations = 0;
  SolveCounters counters;
  for (auto _ : state) {
    const double t0 = now();
    const IlqgResult r = solve_ilqg(*dynamics, problem, zero, options);
    const double t1 = now();
    const IlqgResult r0 = solve_ilqg(*dynamics, problem, zero, fixed_part);
    const double t2 = now();
    benchmark::DoNotOptimize(r0.cost);
    state.SetIterationTime(((t1 - t0) - (t2 - t1)) / std::max(r.iterations, 1));
    counters.add(r);
  }
  counters.report(state);
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// In thread CPU time, so that other processes on a shared machine do not inflate it.
void BM_Iteration(benchmark::State& state, Backend b, int which, ActuatorSet set) {
  iteration_differential(state, b, which, set, {}, thread_cpu_seconds);
}

// In wall time, serial or with IlqgOptions::pool: one worker beside the solving thread
// (engine/ilqg.h), the 2 cores of the target machine; wall time, since half of the
// work runs on another thread. Pooled shares whatever the plant (pool_min_rollout_ms
// = 0), so the analytic rows show what sharing would cost there. The plans are the
// serial ones to the bit (tests/planner/test_parallel_solve.cpp): the counters agree.
void BM_IterationWall(benchmark::State& state, Backend b, int which, ActuatorSet set, bool pooled) {
  static ThreadPool pool(1);
  IlqgOptions options;
  if (pooled) {
    options.pool = &pool;
    options.pool_min_rollout_ms = 0.0;
  }
  iteration_differential(state, b, which, set, options, wall_seconds);
}

// One iteration from a converged warm start (max_iterations = 1), the same
// differential: T(max_iterations = 1) - T(max_iterations = 0), both from the converged
// controls. At a converged plan an iteration is not a typical one: with the analytic
// back-end the line search finds no decrease and tries all its 12 steps (an upper
// bound); with MuJoCo the gradient test stops before the line search (a lower bound).
void BM_IterationWarm(benchmark::State& state, Backend b, int which, ActuatorSet set) {
  auto dynamics = make_dynamics(b);
  const OptimalControlProblem problem = paper_problem(which, set);
  const std::vector<Control> warm = solve_ilqg(*dynamics, problem, zero_controls()).plan.controls;
  IlqgOptions one, none;
  one.max_iterations = 1;
  none.max_iterations = 0;
  SolveCounters counters;
  for (auto _ : state) {
    const double t0 = thread_cpu_seconds();
    const IlqgResult r = solve_ilqg(*dynamics, problem, warm, one);
    const double t1 = thread_cpu_seconds();
    const IlqgResult r0 = solve_ilqg(*dynamics, problem, warm, none);
    const double t2 = thread_cpu_seconds();
    benchmark::DoNotOptimize(r0.cost);
    state.SetIterationTime((t1 - t0) - (t2 - t1));
    counters.add(r);
  }
  counters.report(state);
}

const bool registered = [] {
  for_each_problem([](Backend b, int which, ActuatorSet set, const std::string& suffix) {
    auto* bm = add("BM_Solve/" + suffix, BM_Solve, b, which, set)->Unit(benchmark::kMillisecond);
    if (b == Backend::kMujoco) bm->MinTime(0.5);
  });
  for_each_problem([](Backend b, int which, ActuatorSet set, const std::string& suffix) {
    // Manual time is a fraction of the wall time here (two solves per iteration
    // are timed to report one iteration), so fix the count instead of a MinTime.
    add("BM_Iteration/" + suffix, BM_Iteration, b, which, set)
        ->UseManualTime()
        ->Unit(benchmark::kMicrosecond)
        ->Iterations(b == Backend::kMujoco ? 2 : 20);
  });
  for_each_problem([](Backend b, int which, ActuatorSet set, const std::string& suffix) {
    for (bool pooled : {false, true}) {
      add(std::string(pooled ? "BM_IterationWall/pooled/" : "BM_IterationWall/serial/") + suffix,
          BM_IterationWall, b, which, set, pooled)
          ->UseManualTime()
          ->Unit(benchmark::kMicrosecond)
          ->Iterations(b == Backend::kMujoco ? 4 : 20);
    }
  });
  for (Backend b : kBackends) {
    add(std::string("BM_IterationWarm/") + name(b) + "/case1/hybrid", BM_IterationWarm, b, 1,
        ActuatorSet::kHybrid)
        ->UseManualTime()
        ->Unit(benchmark::kMicrosecond)
        ->Iterations(b == Backend::kMujoco ? 20 : 2000);
  }
  return true;
}();

}  // namespace
}  // namespace has::bench
