// The ankle's search for the best plan: escaping the poor local optima of the slack
// strings. A muscle whose string is slack
// has no gradient, so ILQG started from zero controls can stall far from the best
// plan (the pneumatic-only runs do). plan_best() runs ILQG from several starts and
// keeps the cheapest result under the requested slack law:
//  - each start is first solved with a smoothed slack flag, the width shrinking
//    towards the requested law (continuation), the flag's gradient reaching across
//    the slack region while it is wide; the hard flag's force jumps by tens of newtons
//    where a string comes taut, so the chain goes down to widths far below 0.01;
//  - starts: zero controls, co-contraction of both valves (both strings taut), random
//    piecewise-constant controls, a straight line in state space, and the other
//    actuator sets' best starts projected onto this one's mask. A hybrid plan also
//    finishes both single sets' plans exactly as their own requests would and starts
//    from them, so it is never worse than either single set. A warm start is already a
//    plan under the requested law, so it skips the continuation.
// Under the hard law the cheapest few of them, and the cheapest few of their
// continuations' last smooth stages, are finally polished over mode schedules
// (ankle/schedule_polish.h), each reported as the start "mode polish of <its start>"
// or "mode polish of <its start> (smooth <width>)"; a polish that reaches an incumbent
// an earlier one passed stops there (ankle/polish_paths.h).
// Every start of every set is one task on a shared ThreadPool. The plan is anytime:
// each time the best plan so far improves, PlanHooks::on_improvement sees it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "ankle/dynamics_model.h"
#include "ankle/ilqg.h"
#include "ankle/problem.h"
#include "ankle/schedule_polish.h"
#include "engine/plan_result.h"
#include "engine/thread_pool.h"

namespace has {

struct EscapeOptions {
  bool enabled = true;                             // false: one ILQG solve from zero controls
  // Smooth-flag widths, widest first; stages at or below a smooth law's own width are skipped.
  std::vector<double> continuation_widths = {0.05, 0.02, 0.01, 0.005, 0.002, 0.001, 0.0005};
  std::vector<double> co_contraction_levels = {0.3};       // constant vv1 = vv2 starts
  // A feasibility-driven start (solve_fddp) from states on the straight line x0 -> x_des
  // with zero controls: linearised along the line, not along a rollout that may leave
  // the strings slack. Its first stage starts from the line; the others from the
  // previous stage's controls.
  bool straight_line_start = true;
  // The same line with its state guess carried through the whole continuation
  // ("carried straight line"): every stage, the last one too, is solved
  // feasibility-driven from the previous stage's states, so narrowing the width cannot
  // throw the trajectory out of its basin. On random-2011-095 the first start's stages
  // drifted from 0.0033 at width 0.05 to 0.0116 at 0.005 while the carried states
  // stayed in IPOPT's basin (0.0024); replacing the first start instead of adding this
  // one lost -027's best plan (docs/optimality.md).
  bool carried_line_start = true;
  // Its stages' cap: the first one, from the line's gaps, needed 386 iterations on
  // random-2011-095 and ended in a poorer basin when capped at 200.
  int carried_stage_max_iterations = 500;
  int random_starts = 2;  // deterministic pseudo-random piecewise-constant control starts
  // Start from the other actuator sets' plans (the hybrid also from their whole,
  // polished plans: twice the search, for the guarantee that it is never worse).
  bool cross_warm_starts = true;
  // The smooth stages only have to find the basin: a loose tolerance and a cap.
  double stage_cost_tolerance = 1e-5;
  int stage_max_iterations = 60;
  IlqgOptions ilqg;                                // the final stage, under the requested law
  // Under the hard law, the cheapest `polished_starts` distinct plans are then
  // polished over mode schedules (ankle/schedule_polish.h) on the back-end's reference
  // model (DynamicsModel::reference_plant), each solved once more under the hard law
  // by the back-end from the polish's controls (for its gains); kept only when cheaper.
  SchedulePolishOptions mode_polish;
  int polished_starts = 3;
  // ... and, for each width here and for the last stage, the cheapest distinct smooth
  // stages of the continuation at that width, polished from their hard-law rollout (the
  // certificate's smooth stages polished reach optima the hard-law solves miss; its
  // stages end at 0.005, whose basins the narrower widths can leave).
  int polished_smooth_stages = 3;
  std::vector<double> polished_stage_widths = {0.005};
  // ... each also from its own states' schedule when that differs from the rollout's:
  // the hard-law rollout of a smooth stage's controls can leave the stage's basin
  // (random-2011-171 and -063, docs/optimality.md).
  bool polish_stages_from_own_modes = true;
  // Polishes per candidate: after the first, the finishing solve's plan is polished
  // again while that lowers the cost.
  int polish_rounds = 3;
  // When the cheapest polish, the one that gave the best plan or one that found
  // nothing cheaper than it, ended on its solve budget
  // (SchedulePolishResult::exhausted), the best plan is polished on with this budget
  // per round (0: not). random-2011-165's best plan needed 80 more solves to reach a
  // schedule with no cheaper neighbour, and cost 15 % less there (docs/optimality.md).
  int extended_polish_solves = 200;
  // The candidates' polishes share one memo of their fixed-schedule solves
  // (ankle/polish_memo.h): a solve met again is looked up, not redone. The plan is the
  // same to the bit either way; false only to measure what it saves.
  bool share_polish_solves = true;
  // A polish that reaches an incumbent an earlier polish of the same plan passed (the
  // same schedule at the same cost, with at least its budget left) stops there
  // (ankle/polish_paths.h): the earlier one searched on from there. Listed with
  // StartReport::joined naming it. Deterministic either way, not the same bits.
  bool join_polish_paths = true;
  // Under a smooth law, where no mode polish follows, the best plan is solved on from
  // its controls for at most this many iterations (0: not), with the cost test that
  // also needs the full step's model to see convergence
  // (IlqgOptions::cost_test_needs_full_step_model): on narrow widths ILQG converges
  // slowly, and its plain cost test stops on steps the line search cut short.
  int smooth_finish_iterations = 2000;
  // Wall-clock budget of the whole plan in ms (0: none). When it ends the search, the
  // best plan found so far is returned with PlanResult::budget_exhausted set.
  double budget_ms = 0.0;
};

// The most mode polishes a hard-law plan runs: the cheapest plans, and the cheapest
// smooth stages at each width of polished_stage_widths and at the last stage (each
// twice with polish_stages_from_own_modes), and the extension of the best.
inline int max_polishes(const EscapeOptions& o) {
  const int per_stage = o.polish_stages_from_own_modes ? 2 : 1;
  return o.polished_starts +
         per_stage * o.polished_smooth_stages * (static_cast<int>(o.polished_stage_widths.size()) + 1) +
         (o.extended_polish_solves > 0 ? 1 : 0);
}

using engine::StartReport;
using PlanResult = engine::PlanResult<kStateDim, kControlDim>;
using PlanHooks = engine::PlanHooks<kStateDim, kControlDim>;

// `dynamics` carries the requested slack law (law, width); copies are made per start.
PlanResult plan_best(const DynamicsModel& dynamics, const OptimalControlProblem& problem,
                     SlackLaw law, double width, const EscapeOptions& options = {},
                     const PlanHooks& hooks = {});

}  // namespace has
