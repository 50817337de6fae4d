#include "engine/best_optimum.h"

#include <chrono>
#include <cstdio>
#include <memory>

namespace has {
namespace {

struct Start {
  std::string label;
  std::vector<Control> controls;
  bool continuation = true;
};

// One start: continuation through the smooth widths, then the requested law.
IlqgResult solve_with_continuation(const DynamicsModel& prototype,
                                   const OptimalControlProblem& problem, SlackLaw law,
                                   double width, const EscapeOptions& options,
                                   const Start& start, int* iterations) {
  std::unique_ptr<DynamicsModel> dynamics = prototype.clone();
  std::vector<Control> controls = start.controls;
  *iterations = 0;
  IlqgOptions stage_options = options.ilqg;
  stage_options.cost_tolerance = options.stage_cost_tolerance;
  stage_options.max_iterations = options.stage_max_iterations;
  for (double w : start.continuation ? options.continuation_widths : std::vector<double>{}) {
    if (law == SlackLaw::kSmooth && w <= width) break;
    dynamics->set_slack(SlackLaw::kSmooth, w);
    const IlqgResult stage = solve_ilqg(*dynamics, problem, controls, stage_options);
    *iterations += stage.iterations;
    if (stage.termination == IlqgTermination::kCancelled) return stage;
    controls = stage.plan.controls;
  }
  dynamics->set_slack(law, width);
  IlqgResult final_stage = solve_ilqg(*dynamics, problem, controls, options.ilqg);
  *iterations += final_stage.iterations;
  return final_stage;
}

std::string co_contraction_label(double level) {
  char text[48];
  std::snprintf(text, sizeof text, "co-contraction %.2g", level);
  return text;
}

std::vector<Start> basic_starts(const OptimalControlProblem& problem, const EscapeOptions& options) {
  std::vector<Start> starts{{"zero", std::vector<Control>(problem.horizon, Control::Zero())}};
  const bool valves = control_enabled(problem.actuators, kValve1);
  for (double level : valves ? options.co_contraction_levels : std::vector<double>{}) {
    starts.push_back({co_contraction_label(level),
                      std::vector<Control>(problem.horizon, Control(level, level, 0.0))});
  }
  return starts;
}

struct Outcome {
  PlanResult result;
  void consider(const std::string& label, IlqgResult&& r, int iterations) {
    result.starts.push_back({label, r.cost, iterations, r.termination});
    const bool first = result.starts.size() == 1;
    if (first || r.cost < result.best.cost) {
      result.best = std::move(r);
      result.best_start = label;
    }
  }
};

void run_starts(const DynamicsModel& dynamics, const OptimalControlProblem& problem, SlackLaw law,
                double width, const EscapeOptions& options, const std::vector<Start>& starts,
                Outcome* outcome) {
  for (const Start& start : starts) {
    int iterations = 0;
    IlqgResult r = solve_with_continuation(dynamics, problem, law, width, options, start, &iterations);
    const bool cancelled = r.termination == IlqgTermination::kCancelled;
    outcome->consider(start.label, std::move(r), iterations);
    if (cancelled) {
      outcome->result.cancelled = true;
      return;
    }
  }
}

}  // namespace

PlanResult plan_best(const DynamicsModel& dynamics, const OptimalControlProblem& problem,
                     SlackLaw law, double width, const EscapeOptions& options) {
  const auto start_time = std::chrono::steady_clock::now();
  Outcome outcome;
  if (!options.enabled) {
    std::unique_ptr<DynamicsModel> copy = dynamics.clone();
    copy->set_slack(law, width);
    IlqgResult r = solve_ilqg(*copy, problem, std::vector<Control>(problem.horizon, Control::Zero()),
                              options.ilqg);
    const int iterations = r.iterations;
    outcome.result.cancelled = r.termination == IlqgTermination::kCancelled;
    outcome.consider("zero", std::move(r), iterations);
  } else {
    std::vector<Start> starts = basic_starts(problem, options);
    if (options.cross_warm_starts) {
      for (ActuatorSet other : {ActuatorSet::kHybrid, ActuatorSet::kMotorOnly, ActuatorSet::kPneumaticOnly}) {
        if (other == problem.actuators) continue;
        OptimalControlProblem sibling = problem;
        sibling.actuators = other;
        EscapeOptions basic = options;
        basic.cross_warm_starts = false;
        const PlanResult sibling_plan = plan_best(dynamics, sibling, law, width, basic);
        if (sibling_plan.cancelled) {
          outcome.result = sibling_plan;
          return std::move(outcome.result);
        }
        std::vector<Control> projected;
        for (const Control& u : sibling_plan.best.plan.controls) projected.push_back(apply_mask(problem.actuators, u));
        starts.push_back({"from " + std::string(to_string(other)), std::move(projected), false});
      }
    }
    run_starts(dynamics, problem, law, width, options, starts, &outcome);
  }
  outcome.result.total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_time).count();
  return std::move(outcome.result);
}

}  // namespace has
