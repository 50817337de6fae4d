// The pieces an ILQG iteration is made of: one step and one linearisation of each
// back-end, MuJoCo's own mj_step and mjd_transitionFD without our wrapper, a rollout and
// a linearisation of the whole 150-step trajectory, and one backward pass.
#include <chrono>

#include "bench/bench_common.h"

namespace has::bench {
namespace {

// A state in the middle of a Case 1 manoeuvre: string 1 taut, string 2 slack.
const State kX(-0.35, 1.2, 0.4, 0.1, 0.3);
const Control kU(0.6, 0.05, 0.4);

void BM_Step(benchmark::State& state, Backend b) {
  auto dynamics = make_dynamics(b);
  State x = kX;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    State next = dynamics->step(x, kU);
    benchmark::DoNotOptimize(next);
  }
}

void BM_Linearize(benchmark::State& state, Backend b) {
  auto dynamics = make_dynamics(b);
  State x = kX;
  StateMatrix A;
  ControlMatrix B;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    State next = dynamics->linearize(x, kU, &A, &B);
    benchmark::DoNotOptimize(next);
    benchmark::DoNotOptimize(A);
    benchmark::DoNotOptimize(B);
  }
}

// MuJoCo alone on a copy prepared like MujocoDynamics prepares its own (dt, no control
// clamping): what our wrapper (state load/read) adds on top of it.
struct RawMujoco {
  ModelPtr model;
  DataPtr data;
  RawMujoco() : model(mj_copyModel(nullptr, ankle_model())) {
    model->opt.timestep = kDt;
    for (int k = 0; k < model->nu; ++k) model->actuator_ctrllimited[k] = 0;
    data.reset(mj_makeData(model.get()));
    write_state(model.get(), kX, data.get());
    for (int k = 0; k < kControlDim; ++k) data->ctrl[k] = kU[k];
  }
};

void BM_MjStepRaw(benchmark::State& state) {
  RawMujoco mj;
  for (auto _ : state) {
    write_state(mj.model.get(), kX, mj.data.get());  // keep the state from drifting
    mj_step(mj.model.get(), mj.data.get());
    benchmark::ClobberMemory();
  }
}

void BM_MjForwardRaw(benchmark::State& state) {
  RawMujoco mj;
  for (auto _ : state) {
    mj_forward(mj.model.get(), mj.data.get());
    benchmark::ClobberMemory();
  }
}

void BM_MjdTransitionFDRaw(benchmark::State& state) {
  RawMujoco mj;
  mjtNum A[kStateDim * kStateDim], B[kStateDim * kControlDim];
  for (auto _ : state) {
    mjd_transitionFD(mj.model.get(), mj.data.get(), 1e-6, 1, A, B, nullptr, nullptr);
    benchmark::DoNotOptimize(A);
    benchmark::DoNotOptimize(B);
    benchmark::ClobberMemory();
  }
}

// A whole trajectory: what the solver's initial rollout and each line-search trial do.
void BM_Rollout(benchmark::State& state, Backend b) {
  auto dynamics = make_dynamics(b);
  const OptimalControlProblem problem = paper_problem(1, ActuatorSet::kHybrid);
  const std::vector<Control> controls(kHorizon, kU);
  for (auto _ : state) {
    std::vector<State> states = rollout(*dynamics, problem.x0, controls);
    benchmark::DoNotOptimize(states.data());
    benchmark::ClobberMemory();
  }
  state.counters["s_per_step"] =
      benchmark::Counter(kHorizon, benchmark::Counter::kIsIterationInvariantRate |
                                       benchmark::Counter::kInvert);
}

// A_k, B_k along a 150-step trajectory: what the solver's derivative phase does.
void BM_LinearizeTrajectory(benchmark::State& state, Backend b) {
  auto dynamics = make_dynamics(b);
  const OptimalControlProblem problem = paper_problem(1, ActuatorSet::kHybrid);
  const std::vector<Control> controls(kHorizon, kU);
  const std::vector<State> states = rollout(*dynamics, problem.x0, controls);
  std::vector<StateMatrix> A(kHorizon);
  std::vector<ControlMatrix> B(kHorizon);
  for (auto _ : state) {
    for (int k = 0; k < kHorizon; ++k) dynamics->linearize(states[k], controls[k], &A[k], &B[k]);
    benchmark::DoNotOptimize(A.data());
    benchmark::DoNotOptimize(B.data());
    benchmark::ClobberMemory();
  }
}

// One backward pass, timed by the solver itself (IlqgResult.timing.backward_ms): a solve
// with max_iterations = 0 from the converged controls runs the initial rollout, one
// linearisation and the backward pass for the final gains, nothing else. The
// benchmark's time is the backward pass alone (manual time); "passes_ms_total" shows the
// whole call. (Should the pass fail at mu_initial, the retries at a larger mu would be
// included; at the converged plan of the paper's problem it does not fail.)
void BM_BackwardPass(benchmark::State& state, Backend b, int which, ActuatorSet set) {
  auto dynamics = make_dynamics(b);
  const OptimalControlProblem problem = paper_problem(which, set);
  const std::vector<Control> warm = solve_ilqg(*dynamics, problem, zero_controls()).plan.controls;
  IlqgOptions options;
  options.max_iterations = 0;
  double derivs = 0.0, rollout_ms = 0.0, total = 0.0;
  for (auto _ : state) {
    const IlqgResult r = solve_ilqg(*dynamics, problem, warm, options);
    state.SetIterationTime(r.timing.backward_ms * 1e-3);
    derivs += r.timing.derivatives_ms;
    rollout_ms += r.timing.rollout_ms;
    total += r.solve_ms;
  }
  using benchmark::Counter;
  state.counters["derivs_ms"] = Counter(derivs, Counter::kAvgIterations);
  state.counters["rollout_ms"] = Counter(rollout_ms, Counter::kAvgIterations);
  state.counters["call_ms"] = Counter(total, Counter::kAvgIterations);
}

const bool registered = [] {
  for (Backend b : kBackends) {
    const std::string n = name(b);
    benchmark::RegisterBenchmark(("BM_Step/" + n).c_str(), BM_Step, b);
    benchmark::RegisterBenchmark(("BM_Linearize/" + n).c_str(), BM_Linearize, b);
  }
  benchmark::RegisterBenchmark("BM_MjStepRaw", BM_MjStepRaw);
  benchmark::RegisterBenchmark("BM_MjForwardRaw", BM_MjForwardRaw);
  benchmark::RegisterBenchmark("BM_MjdTransitionFDRaw", BM_MjdTransitionFDRaw);
  for (Backend b : kBackends) {
    const std::string n = name(b);
    benchmark::RegisterBenchmark(("BM_Rollout/" + n).c_str(), BM_Rollout, b)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_LinearizeTrajectory/" + n).c_str(), BM_LinearizeTrajectory, b)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_BackwardPass/" + n + "/case1/hybrid").c_str(), BM_BackwardPass,
                                 b, 1, ActuatorSet::kHybrid)
        ->UseManualTime()
        ->Unit(benchmark::kMicrosecond);
  }
  return true;
}();

}  // namespace
}  // namespace has::bench
