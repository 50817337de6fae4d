// The mode-schedule polish on the paper's twelve runs (docs/optimality.md): for each,
// the default plan with and without the polish (and, as a baseline, the plan followed
// by mode iteration without rows), its cost over the certificate's best
// (docs/certificate.md's table, re-rolled on the same model) and the wall time. Not a
// Google Benchmark: one plan per run and variant, printed as a Markdown table.
//   build/bench/paper_polish_report [--no-baseline]
#include <chrono>
#include <cstdio>
#include <cstring>

#include "ankle/best_optimum.h"
#include "bench/bench_common.h"

namespace has::bench {
namespace {

struct PaperRun {
  int which;
  ActuatorSet set;
  Control Wu;
  double certificate_best;  // docs/certificate.md, with the certificate's own polish
};

const PaperRun kRuns[] = {
    {1, ActuatorSet::kMotorOnly, Control(0.1, 0.1, 1e-4), 3.61437e-5},
    {1, ActuatorSet::kPneumaticOnly, Control(0.1, 0.1, 1e-4), 0.00966381},
    {1, ActuatorSet::kHybrid, Control(0.1, 0.1, 1e-4), 3.61437e-5},
    {2, ActuatorSet::kMotorOnly, Control(0.1, 0.1, 1e-4), 3.61078},
    {2, ActuatorSet::kPneumaticOnly, Control(0.1, 0.1, 1e-4), 0.0259777},
    {2, ActuatorSet::kHybrid, Control(0.1, 0.1, 1e-4), 0.000625533},
    {1, ActuatorSet::kMotorOnly, Control(1e-4, 0.1, 0.1), 0.0360912},
    {1, ActuatorSet::kPneumaticOnly, Control(1e-4, 0.1, 0.1), 0.00226287},
    {1, ActuatorSet::kHybrid, Control(1e-4, 0.1, 0.1), 0.00219883},
    {2, ActuatorSet::kMotorOnly, Control(1e-4, 0.1, 0.1), 3.75902},
    {2, ActuatorSet::kPneumaticOnly, Control(1e-4, 0.1, 0.1), 0.0026975},
    {2, ActuatorSet::kHybrid, Control(1e-4, 0.1, 0.1), 0.00263637},
};

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

int run(bool baseline) {
  std::printf("| run | certificate best | plan before | ratio | ms | plan after | ratio | ms | polish start |%s\n",
              baseline ? " mode iteration | ratio | first solve only | ratio | polish solves / moves kept / ms |" : "");
  std::printf("|---|---|---|---|---|---|---|---|---|%s\n", baseline ? "---|---|---|---|---|" : "");
  for (const PaperRun& r : kRuns) {
    OptimalControlProblem problem = paper_problem(r.which, r.set);
    problem.cost.Wu = r.Wu;
    const auto dynamics = make_dynamics(Backend::kAnalytic);
    EscapeOptions before;
    before.mode_polish.enabled = false;
    auto t0 = std::chrono::steady_clock::now();
    const PlanResult b = plan_best(*dynamics, problem, SlackLaw::kHard, plant().slack_width, before);
    const double b_ms = ms_since(t0);
    t0 = std::chrono::steady_clock::now();
    const PlanResult a = plan_best(*dynamics, problem, SlackLaw::kHard, plant().slack_width, EscapeOptions{});
    const double a_ms = ms_since(t0);
    std::printf("| case %d %s %s | %.6g | %.6g | %.4f | %.0f | %.6g | %.4f | %.0f | %s |", r.which,
                set_name(r.set).c_str(), r.Wu[0] == 0.1 ? "default" : "printed", r.certificate_best,
                b.best.cost, b.best.cost / r.certificate_best, b_ms, a.best.cost,
                a.best.cost / r.certificate_best, a_ms, a.best_start.c_str());
    if (baseline) {
      // From the plan before: mode iteration (no rows); the rows' solve under the plan's
      // own schedule with no neighbour moves; and the polish itself, for its counts.
      const auto& analytic = static_cast<const AnalyticDynamics&>(*dynamics);
      const SchedulePolishResult m = iterate_schedule(analytic, problem, b.best.plan.controls);
      SchedulePolishOptions first_only;
      first_only.max_solves = 1;
      const SchedulePolishResult f = polish_schedule(analytic, problem, b.best.plan.controls, first_only);
      const SchedulePolishResult p = polish_schedule(analytic, problem, b.best.plan.controls);
      std::printf(" %.6g | %.4f | %.6g | %.4f | %d / %d / %.0f |", m.cost, m.cost / r.certificate_best, f.cost,
                  f.cost / r.certificate_best, p.solves, p.flips_kept, p.ms);
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace
}  // namespace has::bench

int main(int argc, char** argv) {
  const bool baseline = !(argc > 1 && std::strcmp(argv[1], "--no-baseline") == 0);
  return has::bench::run(baseline);
}
