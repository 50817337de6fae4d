// The planner's answer to the hard string flag: a polish over mode schedules, the last
// stage of plan_best under the hard law.
//
// Under the hard law (eq. 2's h in {0, 1}) the best plans keep a string exactly at the
// edge of tautness over runs of knots. ILQG cannot follow that edge: the hard flag's
// derivative is zero, and its line search rolls out the force's jump. Held to one mode
// schedule (which strings are taut at each knot, ankle/scheduled_dynamics.h) the
// problem is smooth, and each state is kept on its mode's side of the switch by linear
// rows on the string margins (margin >= +delta where taut, <= -delta where slack),
// priced by the engine's augmented Lagrangian (engine/augmented_lagrangian.h). ILQG
// solves that; its controls, re-rolled under the hard law, are a plan of the requested
// problem with the same cost wherever the rows hold.
//
// Then neighbouring schedules, first improvement kept, never one visited before: a run
// of knots whose rows are pressed (non-zero multiplier: the optimum pushes against a
// switch there, the harder the earlier), and each switch moved one knot earlier or
// later (discrete switching times, which no multiplier prices); after those, each
// handover moved as a whole: a switch of one muscle and the nearest switch of the
// other, both one knot earlier or both one later. The search ends at a schedule with
// no cheaper neighbour, or at its solve budget. The certificate's polish
// (certify/mode_polish.h) makes the same moves but the handover shifts, with IPOPT;
// the two share no code.
//
// Every cost is the controls re-rolled under the hard law, and the result is never
// dearer than the controls given (their own cost is the first candidate).
#pragma once

#include <functional>
#include <vector>

#include "ankle/analytic_dynamics.h"
#include "ankle/polish_memo.h"
#include "ankle/problem.h"
#include "ankle/scheduled_dynamics.h"
#include "engine/augmented_lagrangian.h"

namespace has {

struct SchedulePolishOptions {
  bool enabled = true;
  int max_solves = 24;       // fixed-schedule solves per polish, the first one included
  // delta: each state this far on its mode's side (string length units; margins are
  // O(0.1) on the paper's plant). Each solve stops at a violation of delta / 10, so a
  // taut string's margin stays >= 0.9 delta > 0 and a slack one's <= -0.9 delta < 0:
  // the hard law then agrees with the schedule. The cost grows with delta where rows
  // are pressed (1e-6 left the printed-order Case 1 pneumatic run 0.07 % dearer
  // than 1e-7, docs/optimality.md); 1e-7 is the certificate's choice too.
  double margin = 1e-7;
  double pressed = 1e-10;    // a row is pressed when its multiplier exceeds this
  // Handover shifts as neighbours too. On random-2011-075 (pneumatic) one string took
  // over from the other between knots 115 and 122; each switch moved alone cost more,
  // both moved one knot earlier reached the best known (docs/optimality.md).
  bool handover_shifts = true;
  engine::AugmentedLagrangianOptions solve = default_solve();  // violation_tolerance: see margin
  // With solve.ilqg.pool, while it has an idle core the neighbours are solved in
  // pairs, the second there, and judged in the serial order: the same polish, sooner.

  // A fixed-mode optimum often holds the motor on its bound and a string on its edge,
  // where ILQG needs hundreds of iterations: with 100, random-2011-043 ended 0.2 %
  // above the certificate (docs/optimality.md). A first penalty of 1e5 reached it too,
  // but made -093's plan 20 times slower.
  static engine::AugmentedLagrangianOptions default_solve() {
    engine::AugmentedLagrangianOptions o;
    o.ilqg.cost_tolerance = 1e-10;
    o.ilqg.max_iterations = 400;
    return o;
  }
};

struct SchedulePolishResult {
  std::vector<Control> controls;  // the cheapest found (the given ones if none is cheaper)
  double cost = 0.0;              // re-rolled under the hard law
  double given_cost = 0.0;        // the given controls' re-rolled cost
  int solves = 0;                 // fixed-schedule solves
  int repeats = 0;                // of which answered by the memo (done before in the plan)
  int iterations = 0;             // ILQG iterations over every solve
  int flips_kept = 0;             // neighbour moves that lowered the cost
  bool joined = false;            // a PolishStop ended it at a schedule another polish had reached
  // max_solves ended it with neighbours of the incumbent unsolved: a cheaper schedule
  // may lie nearby (false at a schedule with no cheaper neighbour, when joined, and
  // when the deadline or the cancel flag stopped it).
  bool exhausted = false;
  // Neighbour solves offered to an idle core as a pair's second (solve.ilqg.pool);
  // the count depends on timing, the polish does not.
  int offered_ahead = 0;
  double ms = 0.0;
};

// Asked at each incumbent (the first schedule's solve, then each cheaper neighbour)
// with its schedule and hard-law cost: true ends the polish there with the cheapest
// found so far (SchedulePolishResult::joined). plan_best's polishes stop where an
// earlier one has been at the same cost (ankle/polish_paths.h).
struct PolishPoint {
  const TautSchedule& schedule;
  double cost;       // the incumbent's, re-rolled under the hard law
  int solves_left;   // of this polish's max_solves
  int rounds_left;   // polishes after this one (plan_best's polish_rounds; 0 here)
};
using PolishStop = std::function<bool(const PolishPoint&)>;

// The controls' cost re-rolled from x0 under `hard` (the requested plant, hard law).
double hard_cost(AnalyticDynamics& hard, const OptimalControlProblem& problem, const std::vector<Control>& controls);

// The mode rows of a schedule: at knots 1..N-1, for each muscle, margin >= delta when
// taut, -margin >= delta when slack (x_0 is given, so knot 0 keeps its own mode).
std::vector<engine::LinearStateRow<kStateDim>> schedule_rows(const PlantParameters& p,
                                                             const TautSchedule& schedule, double delta);

// The polish above. `hard` is the requested plant (its law is set to hard for the
// re-rolls); `options.solve.ilqg` carries the plan's deadline and cancel flag. With a
// memo (made for `hard` and `problem`, ankle/polish_memo.h), solves done before are
// looked up, and new ones recorded; the result is the same either way. With `stop`,
// the polish may end early (PolishStop).
SchedulePolishResult polish_schedule(const AnalyticDynamics& hard, const OptimalControlProblem& problem,
                                     const std::vector<Control>& controls,
                                     const SchedulePolishOptions& options = {}, PolishMemo* memo = nullptr,
                                     const PolishStop& stop = {});

// The same from a given first schedule (N entries) instead of the hard-law rollout's:
// a smooth stage's controls re-rolled under the hard law can leave the basin the stage
// found, while its own states' schedule keeps it.
SchedulePolishResult polish_schedule(const AnalyticDynamics& hard, const OptimalControlProblem& problem,
                                     const std::vector<Control>& controls, const TautSchedule& first,
                                     const SchedulePolishOptions& options = {}, PolishMemo* memo = nullptr,
                                     const PolishStop& stop = {});

// The baseline it was measured against: mode iteration without rows. Solve under the
// plan's own schedule, re-roll under the hard law, take that rollout's schedule,
// repeat while the cost falls (at most max_solves solves).
SchedulePolishResult iterate_schedule(const AnalyticDynamics& hard, const OptimalControlProblem& problem,
                                      const std::vector<Control>& controls,
                                      const SchedulePolishOptions& options = {});

}  // namespace has
