#include "engine/best_optimum.h"

#include <chrono>
#include <future>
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

// The starts are independent (each solves on its own clone of the dynamics), so they
// run concurrently; they are considered in their listed order, which keeps the result
// the same as a serial run.
void run_starts(const DynamicsModel& dynamics, const OptimalControlProblem& problem, SlackLaw law,
                double width, const EscapeOptions& options, const std::vector<Start>& starts,
                Outcome* outcome) {
  struct Solved {
    IlqgResult result;
    int iterations = 0;
  };
  std::vector<std::future<Solved>> running;
  for (const Start& start : starts) {
    running.push_back(std::async(std::launch::async, [&, start] {
      Solved s;
      s.result = solve_with_continuation(dynamics, problem, law, width, options, start, &s.iterations);
      return s;
    }));
  }
  for (size_t k = 0; k < starts.size(); ++k) {
    Solved s = running[k].get();
    if (s.result.termination == IlqgTermination::kCancelled) outcome->result.cancelled = true;
    outcome->consider(starts[k].label, std::move(s.result), s.iterations);
  }
}

// The other actuator sets' best plans (without their own cross warm starts), solved
// concurrently, each projected onto this problem's mask.
std::vector<Start> cross_starts(const DynamicsModel& dynamics, const OptimalControlProblem& problem,
                                SlackLaw law, double width, const EscapeOptions& options,
                                bool* cancelled) {
  std::vector<ActuatorSet> others;
  for (ActuatorSet set : {ActuatorSet::kHybrid, ActuatorSet::kMotorOnly, ActuatorSet::kPneumaticOnly}) {
    if (set != problem.actuators) others.push_back(set);
  }
  std::vector<std::future<PlanResult>> siblings;
  for (ActuatorSet other : others) {
    siblings.push_back(std::async(std::launch::async, [&, other] {
      OptimalControlProblem sibling = problem;
      sibling.actuators = other;
      EscapeOptions basic = options;
      basic.cross_warm_starts = false;
      return plan_best(dynamics, sibling, law, width, basic);
    }));
  }
  std::vector<Start> starts;
  for (size_t k = 0; k < others.size(); ++k) {
    const PlanResult sibling = siblings[k].get();
    *cancelled = *cancelled || sibling.cancelled;
    std::vector<Control> projected;
    for (const Control& u : sibling.best.plan.controls) projected.push_back(apply_mask(problem.actuators, u));
    starts.push_back({"from " + std::string(to_string(others[k])), std::move(projected), false});
  }
  return starts;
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
      bool cancelled = false;
      for (Start& s : cross_starts(dynamics, problem, law, width, options, &cancelled)) starts.push_back(std::move(s));
      if (cancelled) {
        outcome.result.cancelled = true;
        return std::move(outcome.result);
      }
    }
    run_starts(dynamics, problem, law, width, options, starts, &outcome);
  }
  outcome.result.total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_time).count();
  return std::move(outcome.result);
}

}  // namespace has
