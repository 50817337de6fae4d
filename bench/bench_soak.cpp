// The soak benchmark (issue 9): an hour of simulated MPC in the studio's live
// simulation, the paper's Case 1 hybrid re-planned on a planner thread every 5 control
// steps, with a seeded random push every 2 to 8 s (|torque| up to 6 N m for 0.05 s).
// It checks that memory stays flat: the resident set is sampled every simulated minute,
// and the counters give it after the first minute, after 15 minutes (the history is
// full, at its cap of app/studio/live_simulation.h, from minute 10), at the end, and the
// growth over the last 45 minutes, which a leak or an uncapped history would show (the
// uncapped history grew 6.7 MB every 10 minutes). Not a test: it takes minutes.
//
//   build/bench/bench_soak                      (docs/benchmarks.md has the numbers)
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <random>

#include "app/planning.h"
#include "app/studio/live_simulation.h"
#include "app/studio/plan_request.h"
#include "scenario/scenario.h"

namespace has::bench {
namespace {

double resident_megabytes() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1e6;
}

void BM_SoakMpcHour(benchmark::State& state) {
  Scenario scenario = paper_case(1);
  scenario.run.mode = RunMode::kMpc;
  scenario.run.replan_every = 5;
  const ModelPtr model = load_scenario_model(scenario);
  PlannerThread main_planner;
  const auto plan = main_planner.wait_for(
      main_planner.submit(studio::make_plan_request(scenario, model.get(), studio::PlannerOptions{})),
      std::chrono::minutes(5));
  if (!plan) {
    state.SkipWithError("the main plan did not arrive");
    return;
  }
  double first_minute = 0.0, fifteen_minutes = 0.0, end = 0.0, peak = 0.0;
  int pushes = 0;
  for (auto _ : state) {
    PlannerThread mpc;
    studio::LiveSimulation sim(&mpc);
    sim.start(studio::trial_setup(scenario.run, model.get(), plan));
    std::mt19937_64 random(2011);
    std::uniform_real_distribution<double> gap(2.0, 8.0), torque(-6.0, 6.0);
    const int steps_per_minute = static_cast<int>(std::lround(60.0 / sim.dt()));
    const int total = 60 * steps_per_minute;
    int next_push = static_cast<int>(gap(random) / sim.dt());
    while (sim.step_index() < total) {
      const int until = std::min({total, next_push, (sim.step_index() / steps_per_minute + 1) * steps_per_minute});
      while (sim.step_index() < until) {
        sim.advance_lockstep(until - sim.step_index());
        if (const auto id = sim.waiting_for()) mpc.wait_for(*id, std::chrono::minutes(1));
      }
      if (sim.step_index() == next_push) {
        sim.push(torque(random), 0.05);
        ++pushes;
        next_push += static_cast<int>(gap(random) / sim.dt());
      }
      if (sim.step_index() % steps_per_minute == 0) {
        const double now = resident_megabytes();
        if (sim.step_index() == steps_per_minute) first_minute = now;
        if (sim.step_index() == 15 * steps_per_minute) fifteen_minutes = now;
        peak = std::max(peak, now);
      }
    }
    end = resident_megabytes();
    state.counters["replans"] = sim.mpc_stats().replans;
    state.counters["history_steps"] = static_cast<double>(sim.history().size());
  }
  state.counters["pushes"] = pushes;
  state.counters["rss_after_1min_MB"] = first_minute;
  state.counters["rss_end_MB"] = end;
  state.counters["rss_peak_MB"] = peak;
  state.counters["rss_after_15min_MB"] = fifteen_minutes;
  state.counters["rss_growth_last_45min_MB"] = end - fifteen_minutes;
}
BENCHMARK(BM_SoakMpcHour)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace has::bench
