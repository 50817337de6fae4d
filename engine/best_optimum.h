// Escaping the poor local optima of the slack strings. A muscle whose string is slack
// has no gradient, so ILQG started from zero controls can stall far from the best
// plan (the pneumatic-only runs do). plan_best() runs ILQG from several starts and
// keeps the cheapest result under the requested slack law:
//  - each start is first solved with a smoothed slack flag, the width shrinking
//    towards the requested law (continuation), the flag's gradient reaching across
//    the slack region while it is wide;
//  - starts: zero controls, co-contraction of both valves (both strings taut), and the
//    solutions of the other actuator sets projected onto this one's mask (warm starts
//    that make the hybrid never worse than either single set). A warm start is
//    already a plan under the requested law, so it skips the continuation.
#pragma once

#include <string>
#include <vector>

#include "engine/dynamics_model.h"
#include "engine/ilqg.h"
#include "engine/problem.h"

namespace has {

struct EscapeOptions {
  bool enabled = true;                             // false: one ILQG solve from zero controls
  std::vector<double> continuation_widths = {0.05, 0.01};  // smooth-flag widths, widest first
  std::vector<double> co_contraction_levels = {0.3};       // constant vv1 = vv2 starts
  bool cross_warm_starts = true;                   // start from the other actuator sets' plans
  // The smooth stages only have to find the basin: a loose tolerance and a cap.
  double stage_cost_tolerance = 1e-5;
  int stage_max_iterations = 60;
  IlqgOptions ilqg;                                // the final stage, under the requested law
};

struct StartReport {
  std::string label;  // "zero", "co-contraction 0.3", "from motor", ...
  double cost = 0.0;  // under the requested slack law
  int iterations = 0; // ILQG iterations over all continuation stages
  IlqgTermination termination = IlqgTermination::kMaxIterations;
};

struct PlanResult {
  IlqgResult best;               // its cost_history and iterations cover the winning start only
  std::string best_start;
  std::vector<StartReport> starts;
  double total_ms = 0.0;         // every start included
  bool cancelled = false;        // a start was cancelled (options.ilqg.cancel): incomplete
};

// `dynamics` carries the requested slack law (law, width); copies are made per start.
PlanResult plan_best(const DynamicsModel& dynamics, const OptimalControlProblem& problem,
                     SlackLaw law, double width, const EscapeOptions& options = {});

}  // namespace has
