// One warm-started MPC re-plan (issue 4's 0.5 ms target): the paper's 150-step problem
// re-planned from the state one control step after a push, warm-started from the
// previous plan shifted by one step, with the MPC settings of ClosedLoopSettings.
#include "bench_common.h"
#include "ankle/best_optimum.h"
#include "sim/closed_loop.h"

namespace has::bench {
namespace {

void BM_MpcReplan(benchmark::State& state, int which, ActuatorSet set) {
  auto dynamics = make_dynamics(Backend::kAnalytic);
  const OptimalControlProblem problem = paper_problem(which, set);
  const Trajectory plan = plan_best(*dynamics, problem, SlackLaw::kHard, 0.01).best.plan;
  OptimalControlProblem from_here = problem;
  from_here.x0 = plan.states[1];
  from_here.x0[kOmega] += 0.05;  // the push the re-plan answers
  std::vector<Control> warm(plan.controls.begin() + 1, plan.controls.end());
  warm.push_back(plan.controls.back());
  const IlqgOptions options = ClosedLoopSettings{}.mpc_ilqg;
  IlqgResult last;
  for (auto _ : state) {
    last = solve_ilqg(*dynamics, from_here, warm, options);
    benchmark::DoNotOptimize(last.cost);
  }
  state.counters["iterations"] = last.iterations;
  state.counters["cost"] = last.cost;
}

// A whole MPC run on the MuJoCo plant (1.5 s, a re-plan every 10 ms, a push at 0.5 s):
// the re-plans as they come in closed loop, most of them warm starts that are nearly
// converged already. Time is per run; the counters give the mean and worst re-plan.
void BM_MpcClosedLoop(benchmark::State& state, int which) {
  auto dynamics = make_dynamics(Backend::kAnalytic);
  const OptimalControlProblem problem = paper_problem(which, ActuatorSet::kHybrid);
  const Trajectory plan = plan_best(*dynamics, problem, SlackLaw::kHard, 0.01).best.plan;
  ClosedLoopSettings settings;
  settings.mode = RunMode::kMpc;
  settings.disturbance = {Disturbance::Kind::kImpulse, 0.5, 5.0, 0.05};
  ClosedLoopResult r;
  for (auto _ : state) {
    r = run_closed_loop(ankle_model(), problem, plan, *dynamics, settings);
    benchmark::DoNotOptimize(r.final_state);
  }
  state.counters["replans"] = r.replans;
  state.counters["replan_ms_mean"] = r.replan_ms_mean;
  state.counters["replan_ms_max"] = r.replan_ms_max;
}

BENCHMARK_CAPTURE(BM_MpcClosedLoop, case1, 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MpcClosedLoop, case2, 2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MpcReplan, case1/hybrid, 1, ActuatorSet::kHybrid)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MpcReplan, case2/hybrid, 2, ActuatorSet::kHybrid)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MpcReplan, case1/pneumatic, 1, ActuatorSet::kPneumaticOnly)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MpcReplan, case1/motor, 1, ActuatorSet::kMotorOnly)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace has::bench
