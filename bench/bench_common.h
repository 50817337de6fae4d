// The paper's problem (Sec. IV, Table II) and the two dynamics back-ends, shared by the
// benchmarks: Case 1 / Case 2, x_des = 0, Wx = diag(100, 20, 0, 0, 0), Wu = diag(0.1,
// 0.1, 0.0001) in the order (vv1, vv2, vm), dt = 0.01, 150 steps, hard slack flag.
#pragma once

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "engine/analytic_dynamics.h"
#include "engine/ilqg.h"
#include "engine/mujoco_dynamics.h"
#include "engine/problem.h"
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
