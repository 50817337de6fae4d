// The pieces an ILQG iteration is made of: one step and one linearisation of each
// back-end, MuJoCo's own mj_step and mjd_transitionFD without our wrapper, a rollout and
// a linearisation of the whole 150-step trajectory, and one backward pass.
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
    dynamics->linearize(x, kU, &A, &B);
    benchmark::DoNotOptimize(A);
    benchmark::DoNotOptimize(B);
  }
}

// MuJoCo alone on a copy with MujocoDynamics' dt and no control clamping, its display
// geometry computed at every step: set against BM_Step and BM_Linearize, what the
// planning copy's preparation saves net of the wrapper's state load and read. The
// "/nocontact" variants set mjDSBL_CONTACT, as MujocoDynamics does (without it the
// collision broadphase runs over the display geoms). "/forward" is mjd_transitionFD
// with one-sided differences.
struct RawMujoco {
  ModelPtr model;
  DataPtr data;
  explicit RawMujoco(bool disable_contact) : model(mj_copyModel(nullptr, ankle_model())) {
    model->opt.timestep = kDt;
    for (int k = 0; k < model->nu; ++k) model->actuator_ctrllimited[k] = 0;
    if (disable_contact) model->opt.disableflags |= mjDSBL_CONTACT;
    data.reset(mj_makeData(model.get()));
    load();
  }
  void load() {
    write_state(model.get(), kX, data.get());
    for (int k = 0; k < kControlDim; ++k) data->ctrl[k] = kU[k];
  }
};

void BM_MjStepRaw(benchmark::State& state, bool disable_contact) {
  RawMujoco mj(disable_contact);
  for (auto _ : state) {
    mj.load();  // keep the state from drifting
    mj_step(mj.model.get(), mj.data.get());
    benchmark::ClobberMemory();
  }
}

void BM_MjdTransitionFDRaw(benchmark::State& state, bool disable_contact, bool centred) {
  RawMujoco mj(disable_contact);
  mjtNum A[kStateDim * kStateDim], B[kStateDim * kControlDim];
  for (auto _ : state) {
    mj.load();
    mjd_transitionFD(mj.model.get(), mj.data.get(), 1e-6, centred ? 1 : 0, A, B, nullptr, nullptr);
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

// Two rollouts of 150 analytic steps from different controls, one after the other or
// stepped knot by knot in turn: what the line search's interleaved trial pairs save
// (each rollout is a chain of dependent steps; two chains overlap in the core).
void BM_RolloutPair(benchmark::State& state, bool interleaved) {
  auto dynamics = make_dynamics(Backend::kAnalytic);
  const OptimalControlProblem problem = paper_problem(1, ActuatorSet::kHybrid);
  const std::vector<Control> ca(kHorizon, kU), cb(kHorizon, Control(0.5, 0.1, 0.3));
  std::vector<State> a(kHorizon + 1), b(kHorizon + 1);
  for (auto _ : state) {
    a[0] = b[0] = problem.x0;
    if (interleaved) {
      for (int k = 0; k < kHorizon; ++k) {
        a[k + 1] = dynamics->step_at(k, a[k], ca[k]);
        b[k + 1] = dynamics->step_at(k, b[k], cb[k]);
      }
    } else {
      for (int k = 0; k < kHorizon; ++k) a[k + 1] = dynamics->step_at(k, a[k], ca[k]);
      for (int k = 0; k < kHorizon; ++k) b[k + 1] = dynamics->step_at(k, b[k], cb[k]);
    }
    benchmark::DoNotOptimize(a.data());
    benchmark::DoNotOptimize(b.data());
    benchmark::ClobberMemory();
  }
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

// One backward pass (manual time, thread CPU): a solve with max_iterations = 0 from the
// converged controls runs the initial rollout, one linearisation of the trajectory and
// the backward pass for the final gains, nothing else; the same rollout and
// linearisation done directly are subtracted. (Should the pass fail at mu_initial, its
// retries at a larger mu would be included; at the converged plan of the paper's
// problem it does not fail.) "timer_us" is the solver's own wall-clock timer of the
// pass (IlqgResult.timing.backward_ms), which agrees on a quiet machine.
void BM_BackwardPass(benchmark::State& state, Backend b, int which, ActuatorSet set) {
  auto dynamics = make_dynamics(b);
  const OptimalControlProblem problem = paper_problem(which, set);
  const std::vector<Control> warm = solve_ilqg(*dynamics, problem, zero_controls()).plan.controls;
  IlqgOptions options;
  options.max_iterations = 0;
  std::vector<StateMatrix> A(kHorizon);
  std::vector<ControlMatrix> B(kHorizon);
  double timer_ms = 0.0;
  for (auto _ : state) {
    const double t0 = thread_cpu_seconds();
    const IlqgResult r = solve_ilqg(*dynamics, problem, warm, options);
    const double t1 = thread_cpu_seconds();
    const std::vector<State> states = rollout(*dynamics, problem.x0, r.plan.controls);
    for (int k = 0; k < kHorizon; ++k) dynamics->linearize(states[k], r.plan.controls[k], &A[k], &B[k]);
    benchmark::DoNotOptimize(A.data());
    const double t2 = thread_cpu_seconds();
    state.SetIterationTime((t1 - t0) - (t2 - t1));
    timer_ms += r.timing.backward_ms;
  }
  state.counters["timer_us"] =
      benchmark::Counter(1000.0 * timer_ms, benchmark::Counter::kAvgIterations);
}

const bool registered = [] {
  for (Backend b : kBackends) {
    const std::string n = name(b);
    add(("BM_Step/" + n).c_str(), BM_Step, b);
    add(("BM_Linearize/" + n).c_str(), BM_Linearize, b);
  }
  add("BM_RolloutPair/one_after_the_other", BM_RolloutPair, false)->Unit(benchmark::kMicrosecond);
  add("BM_RolloutPair/interleaved", BM_RolloutPair, true)->Unit(benchmark::kMicrosecond);
  add("BM_MjStepRaw", BM_MjStepRaw, false);
  add("BM_MjStepRaw/nocontact", BM_MjStepRaw, true);
  add("BM_MjdTransitionFDRaw", BM_MjdTransitionFDRaw, false, true);
  add("BM_MjdTransitionFDRaw/nocontact", BM_MjdTransitionFDRaw, true, true);
  add("BM_MjdTransitionFDRaw/nocontact/forward", BM_MjdTransitionFDRaw, true,
                               false);
  for (Backend b : kBackends) {
    const std::string n = name(b);
    add(("BM_Rollout/" + n).c_str(), BM_Rollout, b)
        ->Unit(benchmark::kMicrosecond);
    add(("BM_LinearizeTrajectory/" + n).c_str(), BM_LinearizeTrajectory, b)
        ->Unit(benchmark::kMicrosecond);
    add(("BM_BackwardPass/" + n + "/case1/hybrid").c_str(), BM_BackwardPass,
                                 b, 1, ActuatorSet::kHybrid)
        ->UseManualTime()
        ->Unit(benchmark::kMicrosecond)
        ->Iterations(b == Backend::kMujoco ? 50 : 2000);  // a call is 60x its pass with MuJoCo
  }
  return true;
}();

}  // namespace
}  // namespace has::bench
