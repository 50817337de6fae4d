#include "ankle/schedule_polish.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

#include "ankle/ilqg.h"
#include "engine/offered_task.h"
#include "engine/thread_pool.h"

namespace has {
namespace {

using Row = engine::LinearStateRow<kStateDim>;
using Solve = engine::AugmentedLagrangianResult<kStateDim, kControlDim>;

// A run of knots [first, last] of one muscle whose modes to flip; lower priority first.
struct FlipRun {
  int muscle = 0;
  int first = 0, last = 0;
  double priority = 0.0;
};

// A neighbour: one run flipped, or two (one per muscle) for a handover shift, which
// comes after every single-muscle move.
struct Move {
  FlipRun run;
  std::optional<FlipRun> paired;
};

// One fixed-schedule solve and its controls' hard-law cost.
struct Tried {
  TautSchedule schedule;
  Solve solve;
  double cost = INFINITY;
};

// schedule_rows() lists knot k's rows as 2 (k - 1) + muscle.
int row_index(int knot, int muscle) { return 2 * (knot - 1) + muscle; }

// Runs of knots whose row is pressed: the optimum pushes against the switch there.
// Most promising of all (priority < 0, the harder the push the earlier).
void add_pressed_runs(const Tried& t, double pressed, std::vector<FlipRun>* runs) {
  const int N = static_cast<int>(t.schedule.size());
  const std::vector<double>& lambda = t.solve.multipliers;
  for (int muscle = 0; muscle < 2; ++muscle) {
    FlipRun run{muscle, -1, -1, 0.0};
    for (int k = 1; k <= N; ++k) {
      const double push = k < N ? lambda[static_cast<std::size_t>(row_index(k, muscle))] : 0.0;
      if (push > pressed) {
        if (run.first < 0) run.first = k;
        run.last = k;
        run.priority -= push;
      } else if (run.first >= 0) {
        runs->push_back(run);
        run = {muscle, -1, -1, 0.0};
      }
    }
  }
}

// The knots where muscle m's mode changes (k: knot k differs from knot k - 1).
std::vector<int> switches(const TautSchedule& schedule, int m) {
  std::vector<int> at;
  for (int k = 2; k < static_cast<int>(schedule.size()); ++k) {
    if (schedule[k][m] != schedule[k - 1][m]) at.push_back(k);
  }
  return at;
}

// Each switch moved one knot earlier and one later; the nearer the flipped knot's
// margin is to zero, the more promising.
void add_switch_shifts(const PlantParameters& p, const Tried& t, std::vector<FlipRun>* runs) {
  const std::vector<State>& states = t.solve.solve.plan.states;
  for (int muscle = 0; muscle < 2; ++muscle) {
    for (int k : switches(t.schedule, muscle)) {
      runs->push_back({muscle, k - 1, k - 1, std::abs(string_margins(p, states[k - 1])[muscle])});
      runs->push_back({muscle, k, k, std::abs(string_margins(p, states[k])[muscle])});
    }
  }
}

int nearest(const std::vector<int>& knots, int k) {
  int best = -1;
  for (int j : knots) if (best < 0 || std::abs(j - k) < std::abs(best - k)) best = j;
  return best;
}

// A switch of one muscle and the nearest switch of the other, both moved one knot
// earlier and both one later. Where one string takes over from the other, moving
// either switch alone holds both strings taut (co-contraction) or both slack for a
// knot, which each costs more; moving the handover as a whole may not.
void add_handover_shifts(const Tried& t, std::vector<Move>* moves) {
  const std::vector<int> first = switches(t.schedule, 0), second = switches(t.schedule, 1);
  for (int a : first) {
    for (int b : second) {
      if (nearest(second, a) != b && nearest(first, b) != a) continue;
      const double priority = std::abs(a - b);  // the closer the pair, the earlier
      moves->push_back({{0, a - 1, a - 1, priority}, FlipRun{1, b - 1, b - 1, priority}});
      moves->push_back({{0, a, a, priority}, FlipRun{1, b, b, priority}});
    }
  }
}

std::vector<Move> neighbours(const PlantParameters& p, const Tried& t, const SchedulePolishOptions& options) {
  std::vector<FlipRun> runs;
  if (t.solve.multipliers.size() == 2 * (t.schedule.size() - 1)) add_pressed_runs(t, options.pressed, &runs);
  add_switch_shifts(p, t, &runs);
  std::vector<Move> moves;
  for (const FlipRun& run : runs) moves.push_back({run, std::nullopt});
  if (options.handover_shifts) add_handover_shifts(t, &moves);
  std::stable_sort(moves.begin(), moves.end(), [](const Move& a, const Move& b) {
    if (a.paired.has_value() != b.paired.has_value()) return b.paired.has_value();
    return a.run.priority < b.run.priority;
  });
  return moves;
}

TautSchedule flipped(TautSchedule schedule, const Move& move) {
  for (const FlipRun* run : {&move.run, move.paired ? &*move.paired : nullptr}) {
    if (!run) continue;
    for (int k = run->first; k <= run->last; ++k) schedule[k][run->muscle] = !schedule[k][run->muscle];
  }
  return schedule;
}

// The schedules a scan of `moves` solves, in its order: each move's flip of `base`,
// less those visited before (e.g. undoing the last move) or met earlier in the scan.
std::vector<TautSchedule> scan_order(const TautSchedule& base, const std::vector<Move>& moves,
                                     const std::set<TautSchedule>& visited) {
  std::vector<TautSchedule> order;
  std::set<TautSchedule> seen;
  for (const Move& move : moves) {
    TautSchedule next = flipped(base, move);
    if (visited.count(next) || !seen.insert(next).second) continue;
    order.push_back(std::move(next));
  }
  return order;
}

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

bool stopped(const IlqgResult& r) {
  return r.termination == IlqgTermination::kCancelled || r.termination == IlqgTermination::kTimeBudget;
}

// Shared by both polishes: the hard-law plant and the bookkeeping of the cheapest.
class Polisher {
 public:
  Polisher(const AnalyticDynamics& hard, const OptimalControlProblem& problem,
           const std::vector<Control>& controls, const SchedulePolishOptions& options, PolishMemo* memo)
      : hard_(hard), problem_(problem), options_(options), memo_(memo), begin_(std::chrono::steady_clock::now()) {
    hard_.set_slack(SlackLaw::kHard, 0.0);
    result_.controls = controls;
    result_.given_cost = result_.cost = hard_cost(hard_, problem_, controls);
  }

  const PlantParameters& plant() const { return hard_.parameters(); }
  bool budget_left() const { return result_.solves < options_.max_solves && !stop_; }
  int solves_left() const { return options_.max_solves - result_.solves; }
  void count_offer() { ++result_.offered_ahead; }
  // The pool to hand a solve to, while it has an idle core; else null.
  ThreadPool* idle_pool() const {
    ThreadPool* pool = options_.solve.ilqg.pool;
    return pool && pool->has_idle_core() ? pool : nullptr;
  }

  // Solves `schedule` from `controls`, with or without the rows (or finds the answer
  // in the memo: a repeat counts as a solve, so the budget runs out where it would);
  // keeps the cheapest.
  Tried solve(const TautSchedule& schedule, const std::vector<Control>& controls, bool rows) {
    return record(compute(schedule, controls, rows, nullptr));
  }

  // A solve, or the memo's answer, without the bookkeeping: it touches nothing of the
  // polisher but what it reads, so it may run on another thread. A set `abandon`
  // stops it (its answer is then neither kept nor memoised).
  struct Computed {
    Tried tried;
    bool repeat = false;
  };
  Computed compute(const TautSchedule& schedule, const std::vector<Control>& controls, bool rows,
                   const std::atomic<bool>* abandon) const {
    Computed c{{schedule, {}, INFINITY}, false};
    if (const std::shared_ptr<const PolishSolve> known = memo_ ? memo_->find(schedule, controls, rows) : nullptr) {
      c.tried.solve = known->solve;
      c.tried.cost = known->cost;
      c.repeat = true;
    } else {
      solve_anew(rows, controls, abandon, &c.tried);
      if (memo_ && !stopped(c.tried.solve.solve)) {
        memo_->insert(schedule, controls, rows, std::make_shared<const PolishSolve>(PolishSolve{c.tried.solve, c.tried.cost}));
      }
    }
    return c;
  }

  // Counts a computed solve, in the order of the serial scan, and keeps the cheapest.
  Tried record(Computed c) {
    ++result_.solves;
    result_.repeats += c.repeat;
    Tried& t = c.tried;
    result_.iterations += t.solve.inner_iterations;
    stop_ |= stopped(t.solve.solve);
    if (t.cost < result_.cost) {
      result_.cost = t.cost;
      result_.controls = t.solve.solve.plan.controls;
    }
    return std::move(t);
  }

  void solve_anew(bool rows, const std::vector<Control>& controls, const std::atomic<bool>* abandon,
                  Tried* t) const {
    ScheduledDynamics scheduled(hard_.parameters(), hard_.scheme(), hard_.dt(), t->schedule);
    engine::AugmentedLagrangianOptions o = options_.solve;
    o.violation_tolerance = 0.1 * options_.margin;
    if (!rows) o.max_outer_iterations = 1;
    o.ilqg.abandon = abandon;
    t->solve = engine::solve_augmented_lagrangian(
        scheduled, problem_.engine_problem(),
        rows ? schedule_rows(plant(), t->schedule, options_.margin) : std::vector<Row>{}, controls, o);
    AnalyticDynamics hard = hard_;  // its own copy: this may run on another thread
    t->cost = hard_cost(hard, problem_, t->solve.solve.plan.controls);
    if (!std::isfinite(t->cost)) t->cost = INFINITY;
  }

  std::vector<State> hard_rollout(const std::vector<Control>& controls) {
    return rollout(hard_, problem_.x0, controls);
  }

  // `searched`: the last scan found no cheaper neighbour (a local optimum).
  SchedulePolishResult finish(int flips_kept, bool joined = false, bool searched = false) {
    result_.flips_kept = flips_kept;
    result_.joined = joined;
    result_.exhausted = !searched && !joined && !stop_ && result_.solves >= options_.max_solves;
    result_.ms = elapsed_ms(begin_);
    return std::move(result_);
  }

 private:
  AnalyticDynamics hard_;
  const OptimalControlProblem& problem_;
  const SchedulePolishOptions& options_;
  PolishMemo* const memo_;  // or null
  const std::chrono::steady_clock::time_point begin_;
  SchedulePolishResult result_;
  bool stop_ = false;
};

}  // namespace

double hard_cost(AnalyticDynamics& hard, const OptimalControlProblem& problem, const std::vector<Control>& controls) {
  const std::vector<State> states = rollout(hard, problem.x0, controls);
  for (const State& x : states) if (!x.allFinite()) return INFINITY;
  return problem.cost.total(states, controls);
}

std::vector<Row> schedule_rows(const PlantParameters& p, const TautSchedule& schedule, double delta) {
  std::vector<Row> rows;
  rows.reserve(2 * schedule.size());
  for (int k = 1; k < static_cast<int>(schedule.size()); ++k) {
    for (int m = 0; m < 2; ++m) {
      // The margin L0 keps P_m -+ r theta is linear: its gradient is the row.
      Row row;
      row.a.setZero();
      row.a[m == 0 ? kP1 : kP2] = p.L0 * p.keps;
      row.a[kTheta] = (m == 0 ? -1.0 : 1.0) * p.r;
      if (!schedule[k][m]) row.a = -row.a;
      row.b = delta;
      row.knot = k;
      rows.push_back(row);
    }
  }
  return rows;
}

SchedulePolishResult polish_schedule(const AnalyticDynamics& hard, const OptimalControlProblem& problem,
                                     const std::vector<Control>& controls, const SchedulePolishOptions& options,
                                     PolishMemo* memo, const PolishStop& stop) {
  AnalyticDynamics law = hard;
  law.set_slack(SlackLaw::kHard, 0.0);
  return polish_schedule(hard, problem, controls, hard_schedule(hard.parameters(), rollout(law, problem.x0, controls)),
                         options, memo, stop);
}

SchedulePolishResult polish_schedule(const AnalyticDynamics& hard, const OptimalControlProblem& problem,
                                     const std::vector<Control>& controls, const TautSchedule& first,
                                     const SchedulePolishOptions& options, PolishMemo* memo,
                                     const PolishStop& stop) {
  if (first.size() != controls.size()) {
    throw std::invalid_argument("polish_schedule: the first schedule has " + std::to_string(first.size()) +
                                " knots, the controls " + std::to_string(controls.size()));
  }
  if (memo && !memo->serves(hard, problem)) {
    throw std::logic_error("polish_schedule: the memo was made for another plant or problem");
  }
  Polisher polisher(hard, problem, controls, options, memo);
  Tried incumbent = polisher.solve(first, controls, true);
  if (stop && stop({incumbent.schedule, incumbent.cost, polisher.solves_left(), 0})) return polisher.finish(0, true);
  std::set<TautSchedule> visited = {incumbent.schedule};
  const auto cheaper = [&](const Tried& t) { return t.cost < incumbent.cost * (1.0 - 1e-9); };
  int kept = 0;
  bool moved = true, searched = false;
  while (moved && polisher.budget_left()) {
    moved = false;
    const std::vector<TautSchedule> order =
        scan_order(incumbent.schedule, neighbours(polisher.plant(), incumbent, options), visited);
    const std::vector<Control>& from = incumbent.solve.solve.plan.controls;
    // First improvement in the scan's order. While a core idles the neighbours go in
    // pairs, the second solved there, judged in the same order: the polish is the
    // serial one. A pair's second is waited for before the incumbent changes.
    std::size_t i = 0;
    for (; i < order.size() && polisher.budget_left(); ++i) {
      visited.insert(order[i]);
      Polisher::Computed second;
      std::atomic<bool> abandon{false};  // the pair's second is not wanted after all
      std::optional<OfferedTask> ahead;
      if (ThreadPool* pool = i + 1 < order.size() && polisher.solves_left() >= 2 ? polisher.idle_pool() : nullptr) {
        ahead.emplace(*pool, [&, j = i + 1] { second = polisher.compute(order[j], from, true, &abandon); });
        polisher.count_offer();
      }
      const auto drop_ahead = [&] {
        abandon = true;
        if (ahead) ahead->cancel();
      };
      Tried tried = polisher.solve(order[i], from, true);
      if (cheaper(tried)) {
        drop_ahead();
      } else {
        if (!ahead) continue;
        if (!polisher.budget_left()) {
          drop_ahead();
          break;
        }
        visited.insert(order[++i]);
        ahead->join();
        tried = polisher.record(std::move(second));
        if (!cheaper(tried)) continue;
      }
      incumbent = std::move(tried);
      ++kept;
      if (stop && stop({incumbent.schedule, incumbent.cost, polisher.solves_left(), 0})) {
        return polisher.finish(kept, true);
      }
      moved = true;
      break;
    }
    searched = !moved && i >= order.size();  // every neighbour solved, none cheaper
  }
  return polisher.finish(kept, false, searched);
}

SchedulePolishResult iterate_schedule(const AnalyticDynamics& hard, const OptimalControlProblem& problem,
                                      const std::vector<Control>& controls, const SchedulePolishOptions& options) {
  Polisher polisher(hard, problem, controls, options, nullptr);
  std::vector<Control> current = controls;
  double cost = INFINITY;
  std::set<TautSchedule> visited;
  int kept = 0;
  while (polisher.budget_left()) {
    const TautSchedule schedule = hard_schedule(polisher.plant(), polisher.hard_rollout(current));
    if (!visited.insert(schedule).second) break;  // a cycle, or the schedule is its own
    Tried tried = polisher.solve(schedule, current, false);
    if (!(tried.cost < cost)) break;
    cost = tried.cost;
    current = tried.solve.solve.plan.controls;
    ++kept;
  }
  return polisher.finish(kept);
}

}  // namespace has
