// The paper's problem (Sec. IV, Table II) and the two dynamics back-ends, shared by the
// benchmarks: Case 1 / Case 2, x_des = 0, Wx = diag(100, 20, 0, 0, 0), Wu = diag(0.1,
// 0.1, 0.0001) in the order (vv1, vv2, vm), dt = 0.01, 150 steps, hard slack flag.
#pragma once

#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ankle/analytic_dynamics.h"
#include "ankle/ilqg.h"
#include "ankle/mujoco_dynamics.h"
#include "ankle/problem.h"
#include "model/ankle_model.h"

namespace has::bench {

enum class Backend { kAnalytic, kMujoco };

inline const char* name(Backend b) { return b == Backend::kAnalytic ? "analytic" : "mujoco"; }
inline const char* case_name(int which) { return which == 1 ? "case1" : "case2"; }
inline std::string set_name(ActuatorSet set) { return std::string(to_string(set)); }

inline constexpr Backend kBackends[] = {Backend::kAnalytic, Backend::kMujoco};
inline constexpr int kCases[] = {1, 2};
inline constexpr ActuatorSet kSets[] = {ActuatorSet::kHybrid, ActuatorSet::kMotorOnly,
                                        ActuatorSet::kPneumaticOnly};
inline constexpr double kDt = 0.01;
inline constexpr int kHorizon = 150;

// The shipped MJCF, loaded once (load_ankle_model also installs the callbacks).
inline const mjModel* ankle_model() {
  static const ModelPtr model = load_ankle_model(default_model_path());
  return model.get();
}

inline const PlantParameters& plant() {
  static const PlantParameters p = read_plant_parameters(ankle_model());
  return p;
}

// The analytic back-end with the paper's scheme (explicit Euler, eq. 11); the MuJoCo
// back-end with its own (mj_step's Euler, mjd_transitionFD). Both with the hard flag.
inline std::unique_ptr<DynamicsModel> make_dynamics(Backend b) {
  std::unique_ptr<DynamicsModel> d;
  if (b == Backend::kAnalytic) {
    d = std::make_unique<AnalyticDynamics>(plant(), DiscreteScheme::kExplicitEuler, kDt);
  } else {
    d = std::make_unique<MujocoDynamics>(ankle_model(), kDt);
  }
  d->set_slack(SlackLaw::kHard, plant().slack_width);
  return d;
}

inline OptimalControlProblem paper_problem(int which, ActuatorSet set) {
  OptimalControlProblem p;
  p.x0 = which == 1 ? State(-0.7, 0.0, 0.0, 0.0, 0.0) : State(-1.0, 1.7, 0.0, 0.0, 0.0);
  p.horizon = kHorizon;
  p.cost.x_des = State::Zero();
  p.cost.Wx = State(100.0, 20.0, 0.0, 0.0, 0.0);
  p.cost.Wu = Control(0.1, 0.1, 0.0001);
  p.cost.dt = kDt;
  p.bounds = read_control_bounds(ankle_model());
  p.actuators = set;
  return p;
}

// A DynamicsModel that counts the steps and linearisations made through it and its
// clones (plan_best clones per start). Used for one untimed run before a benchmark's
// timing loop, to report how much work a solve or a plan does.
struct CallCounts {
  long steps = 0;
  long linearizations = 0;
};

class CountingDynamics final : public DynamicsModel {
 public:
  CountingDynamics(std::unique_ptr<DynamicsModel> inner, std::shared_ptr<CallCounts> counts)
      : inner_(std::move(inner)), counts_(std::move(counts)) {}
  State step(const State& x, const Control& u) override {
    ++counts_->steps;
    return inner_->step(x, u);
  }
  void linearize(const State& x, const Control& u, StateMatrix* A, ControlMatrix* B) override {
    ++counts_->linearizations;
    inner_->linearize(x, u, A, B);
  }
  double dt() const override { return inner_->dt(); }
  void set_slack(SlackLaw law, double width) override { inner_->set_slack(law, width); }
  std::unique_ptr<DynamicsModel> clone_model() const override {
    return std::make_unique<CountingDynamics>(inner_->clone_model(), counts_);
  }

 private:
  std::unique_ptr<DynamicsModel> inner_;
  std::shared_ptr<CallCounts> counts_;
};

// Work per run in units of whole trajectories: forward passes (rollouts and line-search
// trials, kHorizon steps each) and linearisations of the whole trajectory.
inline void report_work(benchmark::State& state, const CallCounts& c) {
  state.counters["fwd_passes"] = static_cast<double>(c.steps) / kHorizon;
  state.counters["lin_passes"] = static_cast<double>(c.linearizations) / kHorizon;
}

// With --benchmark_repetitions, also report the fastest repetition: on a shared machine
// the minimum is the least disturbed estimate (mean and median are reported anyway).
inline benchmark::internal::Benchmark* with_min(benchmark::internal::Benchmark* b) {
  return b->ComputeStatistics("min", [](const std::vector<double>& v) {
    return *std::min_element(v.begin(), v.end());
  });
}

// RegisterBenchmark with the "min" statistic.
template <class... Args>
benchmark::internal::Benchmark* add(const std::string& name, Args&&... args) {
  return with_min(benchmark::RegisterBenchmark(name.c_str(), std::forward<Args>(args)...));
}

// Calls `visit(backend, which, set, "backend/caseN/set")` for the whole paper grid.
template <typename Visit>
void for_each_problem(Visit visit) {
  for (Backend b : kBackends) {
    for (int which : kCases) {
      for (ActuatorSet set : kSets) {
        visit(b, which, set, std::string(name(b)) + "/" + case_name(which) + "/" + set_name(set));
      }
    }
  }
}

// This thread's CPU time in seconds. The hand-timed (UseManualTime) benchmarks use it
// rather than the wall clock, so that other processes on a shared machine do not
// inflate them; the solver's own phase timers (IlqgResult.timing) are wall time.
inline double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

inline std::vector<Control> zero_controls() { return std::vector<Control>(kHorizon, Control::Zero()); }

// Sums over the benchmark's iterations of what IlqgResult reports, as per-solve
// averages (kAvgIterations) in the benchmark's counters.
struct SolveCounters {
  double iterations = 0, accepted = 0, solve_ms = 0, rollout_ms = 0, derivatives_ms = 0,
         backward_ms = 0, line_search_ms = 0, cost = 0;
  int converged = 0, runs = 0;

  void add(const IlqgResult& r) {
    iterations += r.iterations;
    accepted += static_cast<double>(r.cost_history.size()) - 1.0;
    solve_ms += r.solve_ms;
    rollout_ms += r.timing.rollout_ms;
    derivatives_ms += r.timing.derivatives_ms;
    backward_ms += r.timing.backward_ms;
    line_search_ms += r.timing.line_search_ms;
    cost = r.cost;
    converged += is_converged(r.termination) ? 1 : 0;
    ++runs;
  }

  void report(benchmark::State& state) const {
    using benchmark::Counter;
    auto avg = [](double v) { return Counter(v, Counter::kAvgIterations); };
    state.counters["iterations"] = avg(iterations);
    state.counters["accepted"] = avg(accepted);
    state.counters["rollout_ms"] = avg(rollout_ms);
    state.counters["derivs_ms"] = avg(derivatives_ms);
    state.counters["backward_ms"] = avg(backward_ms);
    state.counters["linesearch_ms"] = avg(line_search_ms);
    // Everything the solve did (initial rollout, the final linearisation and backward
    // pass for the gains, rejected passes) divided by its iteration count.
    state.counters["us_per_iter"] = iterations > 0 ? 1000.0 * solve_ms / iterations : 0.0;
    state.counters["cost"] = cost;
    state.counters["converged"] = runs > 0 ? static_cast<double>(converged) / runs : 0.0;
  }
};

}  // namespace has::bench
