// ILQG on the paper's problem: one whole solve from zero controls (solve_ilqg, no
// escape from poor optima), and the cost of one iteration.
#include <chrono>

#include "bench/bench_common.h"

namespace has::bench {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// One whole solve from zero controls, default IlqgOptions. Counters: per-solve averages
// of the iteration count and the solver's own phase timers.
void BM_Solve(benchmark::State& state, Backend b, int which, ActuatorSet set) {
  auto dynamics = make_dynamics(b);
  const OptimalControlProblem problem = paper_problem(which, set);
  const std::vector<Control> zero = zero_controls();
  SolveCounters counters;
  for (auto _ : state) {
    const IlqgResult r = solve_ilqg(*dynamics, problem, zero);
    counters.add(r);
    benchmark::DoNotOptimize(r.cost);
  }
  counters.report(state);
}

// The marginal cost of one iteration inside the real solve (manual time):
//   (T(whole solve from zero) - T(same solve with max_iterations = 0)) / iterations.
// The subtracted call is the fixed part of every solve (initial rollout, the final
// linearisation and backward pass that give the returned gains), so what is left is
// the average over the solve's iterations of linearisation + backward pass + line
// search, including backward passes rejected for regularisation and failed line
// searches, exactly as they occur in the paper's problem.
void BM_Iteration(benchmark::State& state, Backend b, int which, ActuatorSet set) {
  auto dynamics = make_dynamics(b);
  const OptimalControlProblem problem = paper_problem(which, set);
  const std::vector<Control> zero = zero_controls();
  IlqgOptions fixed_part;
  fixed_part.max_iterations = 0;
  SolveCounters counters;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const IlqgResult r = solve_ilqg(*dynamics, problem, zero);
    const auto t1 = Clock::now();
    const IlqgResult r0 = solve_ilqg(*dynamics, problem, zero, fixed_part);
    const auto t2 = Clock::now();
    benchmark::DoNotOptimize(r0.cost);
    state.SetIterationTime((seconds(t0, t1) - seconds(t1, t2)) / std::max(r.iterations, 1));
    counters.add(r);
  }
  counters.report(state);
}

// One iteration from a converged warm start (max_iterations = 1), the same
// differential: T(max_iterations = 1) - T(max_iterations = 0), both from the converged
// controls. At a converged plan the line search finds no decrease and tries all its
// steps, so this is an upper bound of an iteration's cost, not a typical one.
void BM_IterationWarm(benchmark::State& state, Backend b, int which, ActuatorSet set) {
  auto dynamics = make_dynamics(b);
  const OptimalControlProblem problem = paper_problem(which, set);
  const std::vector<Control> warm = solve_ilqg(*dynamics, problem, zero_controls()).plan.controls;
  IlqgOptions one, none;
  one.max_iterations = 1;
  none.max_iterations = 0;
  SolveCounters counters;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const IlqgResult r = solve_ilqg(*dynamics, problem, warm, one);
    const auto t1 = Clock::now();
    const IlqgResult r0 = solve_ilqg(*dynamics, problem, warm, none);
    const auto t2 = Clock::now();
    benchmark::DoNotOptimize(r0.cost);
    state.SetIterationTime(seconds(t0, t1) - seconds(t1, t2));
    counters.add(r);
  }
  counters.report(state);
}

const bool registered = [] {
  for (Backend b : kBackends) {
    for (int which : kCases) {
      for (ActuatorSet set : kSets) {
        const std::string suffix =
            std::string(name(b)) + "/" + case_name(which) + "/" + set_name(set);
        auto* bm = benchmark::RegisterBenchmark(("BM_Solve/" + suffix).c_str(), BM_Solve, b, which, set)
                       ->Unit(benchmark::kMillisecond);
        if (b == Backend::kMujoco) bm->MinTime(0.2);
      }
    }
  }
  for (Backend b : kBackends) {
    for (int which : kCases) {
      for (ActuatorSet set : kSets) {
        const std::string suffix =
            std::string(name(b)) + "/" + case_name(which) + "/" + set_name(set);
        auto* bm = benchmark::RegisterBenchmark(("BM_Iteration/" + suffix).c_str(), BM_Iteration, b,
                                                which, set)
                       ->UseManualTime()
                       ->Unit(benchmark::kMicrosecond);
        if (b == Backend::kMujoco) bm->MinTime(0.2);
      }
    }
    const std::string suffix = std::string(name(b)) + "/case1/hybrid";
    benchmark::RegisterBenchmark(("BM_IterationWarm/" + suffix).c_str(), BM_IterationWarm, b, 1,
                                 ActuatorSet::kHybrid)
        ->UseManualTime()
        ->Unit(benchmark::kMicrosecond);
  }
  return true;
}();

}  // namespace
}  // namespace has::bench
