// MPC's solver settings judged on the re-plans MPC really solves (docs/benchmarks.md).
// The paper's twelve runs (two cases, three actuator sets, both Wu orders), each from
// its default plan, under four disturbances, run in closed loop on the MuJoCo plant
// with the analytic planner and the shipped settings; every re-plan (its problem, warm
// start and carried mu) is recorded. Each setting of the re-plan's line search (trials,
// each alpha over the last) and iteration cap then solves the same re-plans, and its cost is compared with the
// cheapest any solve found for that re-plan, a converged one (200 iterations) included.
// So a setting is judged on the same problems, not on a closed loop that the hard
// slack law makes chaotic (its executed cost is given too, as a second view). Costs
// are deterministic; times are this machine's: run it on a quiet machine. Not a Google
// Benchmark: printed as Markdown.
//   build/bench/mpc_settings_report
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ankle/best_optimum.h"
#include "bench/bench_common.h"
#include "sim/closed_loop.h"

namespace has::bench {
namespace {

struct Loop {
  OptimalControlProblem problem;
  Trajectory plan;
  Disturbance disturbance;
  std::string run;  // the paper run: "case 2 hybrid, default Wu"
};

struct Replan {
  MpcReplan replan;
  IlqgOptions options;  // as solved in the shipped loop: its carried mu
  std::size_t loop;     // index of its closed loop
};

struct Setting {
  int line_search_steps;
  double line_search_ratio;
  int max_iterations;
};

// The shipped setting first; the last one converges (the reference).
const Setting kSettings[] = {{12, 0.5, 5}, {8, 0.5, 5}, {6, 0.5, 5}, {4, 0.5, 5},  {8, 0.5, 4},
                             {6, 0.5, 4},  {8, 0.3, 5}, {6, 0.3, 5}, {5, 0.25, 5}, {4, 0.2, 5},
                             {12, 0.5, 200}};
constexpr std::size_t kShipped = 0;
constexpr std::size_t kSettingCount = std::size(kSettings);

const Disturbance kDisturbances[] = {
    {Disturbance::Kind::kNone, 0.0, 0.0, 0.01},
    {Disturbance::Kind::kImpulse, 0.5, 5.0, 0.05},   // the studio's default push
    {Disturbance::Kind::kImpulse, 0.3, -8.0, 0.05},  // early, against the motion
    {Disturbance::Kind::kStep, 0.6, 1.5, 0.01},      // a torque held from 0.6 s
};

std::vector<Loop> loops() {
  std::vector<Loop> all;
  for (const Control& Wu : {Control(0.1, 0.1, 1e-4), Control(1e-4, 0.1, 0.1)}) {
    for (int which : kCases) {
      for (ActuatorSet set : kSets) {
        OptimalControlProblem problem = paper_problem(which, set);
        problem.cost.Wu = Wu;
        const auto dynamics = make_dynamics(Backend::kAnalytic);
        const Trajectory plan = plan_best(*dynamics, problem, SlackLaw::kHard, plant().slack_width).best.plan;
        const std::string run = std::string(case_name(which)) + " " + set_name(set) + ", " +
                                (Wu[0] == 0.1 ? "default" : "printed") + " Wu";
        for (const Disturbance& d : kDisturbances) all.push_back({problem, plan, d, run});
      }
    }
  }
  return all;
}

IlqgOptions with(IlqgOptions options, const Setting& setting) {
  options.line_search_steps = setting.line_search_steps;
  options.line_search_ratio = setting.line_search_ratio;
  options.max_iterations = setting.max_iterations;
  return options;
}

ClosedLoopSettings mpc_settings(const Loop& loop, const Setting& setting) {
  ClosedLoopSettings settings;
  settings.mode = RunMode::kMpc;
  settings.duration_s = loop.problem.horizon * kDt;  // the executed cost is the task's own
  settings.disturbance = loop.disturbance;
  settings.mpc_ilqg = with(settings.mpc_ilqg, setting);
  return settings;
}

// The executed cost of a closed loop under `setting`; `replans`, when given, receives
// its re-plans.
// `index` is the loop's own, for its re-plans.
double closed_loop_cost(const Loop& loop, std::size_t index, const Setting& setting, std::vector<Replan>* replans) {
  ClosedLoopSettings settings = mpc_settings(loop, setting);
  if (replans) {
    settings.on_replan = [replans, index](const MpcReplan& r, const IlqgOptions& o, const IlqgResult&) {
      replans->push_back({r, o, index});
    };
  }
  auto planner = make_dynamics(Backend::kAnalytic);
  const ClosedLoopResult r = run_closed_loop(ankle_model(), loop.problem, loop.plan, *planner, settings);
  std::vector<State> states;
  std::vector<Control> controls;
  for (const ExecutedStep& s : r.steps) {
    states.push_back(s.x);
    controls.push_back(s.u);
  }
  states.push_back(r.final_state);
  return loop.problem.cost.total(states, controls);
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::lround(p * static_cast<double>(v.size() - 1)))];
}

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double fraction_below(const std::vector<double>& v, double bound) {
  return static_cast<double>(std::count_if(v.begin(), v.end(), [&](double x) { return x <= bound; })) /
         static_cast<double>(v.size());
}

struct Solved {
  std::vector<double> cost, ms;
  std::vector<double> ratio;  // cost over the cheapest any setting found for that re-plan
};

// Every setting solves every re-plan, from its warm start and carried mu.
std::vector<Solved> solve_all(const std::vector<Replan>& replans) {
  auto planner = make_dynamics(Backend::kAnalytic);
  std::vector<Solved> solved(kSettingCount);
  for (std::size_t s = 0; s < kSettingCount; ++s) {
    IlqgWorkspace workspace;  // kept across re-plans, as MPC keeps it
    for (const Replan& r : replans) {
      const IlqgResult result = solve_ilqg(*planner, r.replan.problem, r.replan.warm_start,
                                           with(r.options, kSettings[s]), &workspace);
      solved[s].cost.push_back(result.cost);
      solved[s].ms.push_back(result.solve_ms);
    }
  }
  for (std::size_t i = 0; i < replans.size(); ++i) {
    double best = INFINITY;
    for (const Solved& one : solved) best = std::min(best, one.cost[i]);
    for (Solved& one : solved) one.ratio.push_back(one.cost[i] / best);
  }
  return solved;
}

// The shipped setting's re-plans by paper run (four loops each): the targets are per
// re-plan, and the runs differ in how hard their re-plans are. loops() makes each run's
// loops consecutive.
void print_runs(const std::vector<Loop>& all, const std::vector<Replan>& replans, const Solved& shipped) {
  std::printf("\nThe shipped setting by paper run (its four loops):\n\n");
  std::printf("| paper run | re-plans | within 1 %% | ms mean | ms p99 | ms max |\n|---|---|---|---|---|---|\n");
  for (std::size_t first = 0; first < all.size(); first += std::size(kDisturbances)) {
    std::vector<double> ratio, ms;
    for (std::size_t i = 0; i < replans.size(); ++i) {
      if (all[replans[i].loop].run != all[first].run) continue;
      ratio.push_back(shipped.ratio[i]);
      ms.push_back(shipped.ms[i]);
    }
    std::printf("| %s | %zu | %.3f | %.3f | %.3f | %.3f |\n", all[first].run.c_str(), ms.size(),
                fraction_below(ratio, 1.01), mean_of(ms), percentile(ms, 0.99), percentile(ms, 1.0));
  }
}

// One row per setting: its re-plans' ratios and times, and its own closed loops' cost
// against the shipped setting's (none for the converged reference).
void print_settings(const std::vector<Solved>& solved, const std::vector<std::vector<double>>& executed) {
  std::printf("| trials, ratio, iterations | re-plans within 0.1 %% | within 1 %% | ratio p99 | worst | ms mean | "
              "ms p99 | ms max | closed-loop cost / shipped: p10 | median | p90 | geometric mean |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t s = 0; s < kSettingCount; ++s) {
    const Solved& one = solved[s];
    std::printf("| %d, %g, %d | %.3f | %.3f | %.4f | %.4g | %.3f | %.3f | %.3f |", kSettings[s].line_search_steps,
                kSettings[s].line_search_ratio, kSettings[s].max_iterations, fraction_below(one.ratio, 1.001),
                fraction_below(one.ratio, 1.01), percentile(one.ratio, 0.99), percentile(one.ratio, 1.0),
                mean_of(one.ms), percentile(one.ms, 0.99), percentile(one.ms, 1.0));
    if (executed[s].empty()) {
      std::printf(" | | | |\n");
      continue;
    }
    std::vector<double> loop_ratio, log_ratio;
    for (std::size_t i = 0; i < executed[s].size(); ++i) {
      loop_ratio.push_back(executed[s][i] / executed[kShipped][i]);
      log_ratio.push_back(std::log(loop_ratio.back()));
    }
    std::printf(" %.4f | %.4f | %.4f | %.4f |\n", percentile(loop_ratio, 0.1), percentile(loop_ratio, 0.5),
                percentile(loop_ratio, 0.9), std::exp(mean_of(log_ratio)));
  }
}

int run() {
  const std::vector<Loop> all = loops();
  std::vector<Replan> replans;
  std::vector<std::vector<double>> executed(kSettingCount);  // the converged one runs no loop
  for (std::size_t i = 0; i < all.size(); ++i) {
    executed[kShipped].push_back(closed_loop_cost(all[i], i, kSettings[kShipped], &replans));
    for (std::size_t s = 1; s + 1 < kSettingCount; ++s) {
      executed[s].push_back(closed_loop_cost(all[i], i, kSettings[s], nullptr));
    }
  }
  const std::vector<Solved> solved = solve_all(replans);
  std::printf("%zu closed loops, %zu re-plans. A re-plan's ratio: its cost over the cheapest any setting "
              "found for it.\n\n",
              all.size(), replans.size());
  print_settings(solved, executed);
  print_runs(all, replans, solved[kShipped]);
  return 0;
}

}  // namespace
}  // namespace has::bench

int main() { return has::bench::run(); }
