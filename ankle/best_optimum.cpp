#include "ankle/best_optimum.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <algorithm>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "ankle/analytic_dynamics.h"
#include "ankle/polish_paths.h"

namespace has {
namespace {

using Clock = std::chrono::steady_clock;

struct Start {
  std::string label;
  std::vector<Control> controls;
  bool continuation = true;
  std::vector<State> states;  // non-empty: a state guess, solved feasibility-driven first
  bool carry_states = false;  // ... and every stage from the previous stage's states
};

struct SmoothStage {
  double width = 0.0;
  double cost = INFINITY;  // under its own smooth law
  std::vector<Control> controls;
  std::vector<State> states;  // its rollout under that law: a first schedule for the polish
};

struct Solved {
  IlqgResult result;
  int iterations = 0;
  std::vector<engine::StageReport> stages;  // the continuation's, widest first
  // Smooth stages of the continuation kept for the polish (EscapeOptions::
  // polished_stage_widths): under the hard law their schedules can lie in a better
  // basin than the hard solve ends in.
  std::vector<SmoothStage> smooth_stages;
  bool polish_exhausted = false;  // a mode polish of it ended on its solve budget
};

bool stopped(const IlqgResult& r) {
  return r.termination == IlqgTermination::kCancelled || r.termination == IlqgTermination::kTimeBudget;
}

// Folds a solve's stop into the plan's flags; false when it was cancelled (then it is
// not reported).
bool fold_stop(const IlqgResult& r, PlanResult* plan) {
  plan->cancelled |= r.termination == IlqgTermination::kCancelled;
  plan->budget_exhausted |= r.termination == IlqgTermination::kTimeBudget;
  return r.termination != IlqgTermination::kCancelled;
}

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// A start whose rollout diverged has no cost to compare (it reports the initial 0):
// any finite plan beats it.
bool usable(const IlqgResult& r) {
  return r.termination != IlqgTermination::kNonFiniteStart && std::isfinite(r.cost);
}

// Whether `r` (listed at `index`) replaces `best` (listed at `best_index`).
bool beats(const IlqgResult& r, std::size_t index, const IlqgResult& best, std::size_t best_index) {
  if (usable(r) != usable(best)) return usable(r);
  return r.cost < best.cost || (r.cost == best.cost && index < best_index);
}

bool kept_for_polish(const EscapeOptions& options, double width) {
  const std::vector<double>& kept = options.polished_stage_widths;
  return std::find(kept.begin(), kept.end(), width) != kept.end();
}

// One start: continuation through the smooth widths, then the requested law.
Solved solve_with_continuation(const DynamicsModel& prototype, const OptimalControlProblem& problem,
                               SlackLaw law, double width, const EscapeOptions& options,
                               const IlqgOptions& ilqg, const Start& start) {
  std::unique_ptr<DynamicsModel> dynamics = prototype.clone_model();
  std::vector<Control> controls = start.controls;
  Solved solved;
  IlqgOptions stage_options = ilqg;
  stage_options.cost_tolerance = options.stage_cost_tolerance;
  stage_options.max_iterations = start.carry_states ? options.carried_stage_max_iterations : options.stage_max_iterations;
  // While there is a state guess, each solve is feasibility-driven from it. Other starts
  // drop it after their first stage; a carried one takes each stage's states.
  std::vector<State> guess = start.states;
  const auto solve = [&](const IlqgOptions& o) {
    return guess.empty() ? solve_ilqg(*dynamics, problem, controls, o)
                         : solve_fddp(*dynamics, problem, guess, controls, o);
  };
  SmoothStage last;
  for (double w : start.continuation ? options.continuation_widths : std::vector<double>{}) {
    if (law == SlackLaw::kSmooth && w <= width) break;
    dynamics->set_slack(SlackLaw::kSmooth, w);
    IlqgResult stage = solve(stage_options);
    solved.iterations += stage.iterations;
    solved.stages.push_back({w, stage.cost, stage.iterations, stage.termination});
    if (stage.termination == IlqgTermination::kCancelled) {
      solved.result = std::move(stage);
      return solved;
    }
    controls = std::move(stage.plan.controls);
    if (usable(stage)) last = {w, stage.cost, controls, std::move(stage.plan.states)};
    if (!start.carry_states) guess.clear();
    else if (usable(stage)) guess = last.states;
    if (usable(stage) && kept_for_polish(options, w)) solved.smooth_stages.push_back(last);
  }
  // The last stage stands for the narrowest width when the law's own width cut the chain.
  if (std::isfinite(last.cost) && !kept_for_polish(options, last.width)) solved.smooth_stages.push_back(last);
  dynamics->set_slack(law, width);
  solved.result = solve(ilqg);
  solved.iterations += solved.result.iterations;
  return solved;
}

std::string co_contraction_label(double level) {
  char text[48];
  std::snprintf(text, sizeof text, "co-contraction %.2g", level);
  return text;
}

// A deterministic pseudo-random piecewise-constant sequence inside the effective box
// (2 to 5 pieces): diverse starts that land in basins the structured ones miss.
std::vector<Control> random_piecewise_controls(const OptimalControlProblem& problem, int which) {
  std::uint64_t state = 0x2545f4914f6cdd1dULL * static_cast<std::uint64_t>(which + 1);
  const auto uniform = [&state] {
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    return static_cast<double>((state * 0x2545f4914f6cdd1dULL) >> 11) * 0x1.0p-53;
  };
  const ControlBounds box = problem.effective_bounds();
  const int n = problem.horizon;
  const int pieces = 2 + which % 4;
  std::vector<Control> controls(n);
  for (int j = 0; j < pieces; ++j) {
    Control u;
    for (int c = 0; c < kControlDim; ++c) u[c] = box.lower[c] + uniform() * (box.upper[c] - box.lower[c]);
    for (int k = j * n / pieces; k < (j + 1) * n / pieces; ++k) controls[k] = u;
  }
  return controls;
}

std::vector<Start> basic_starts(const OptimalControlProblem& problem, const EscapeOptions& options) {
  std::vector<Start> starts{{"zero", std::vector<Control>(problem.horizon, Control::Zero()), true, {}}};
  const bool valves = control_enabled(problem.actuators, kValve1);
  for (double level : valves ? options.co_contraction_levels : std::vector<double>{}) {
    starts.push_back({co_contraction_label(level),
                      std::vector<Control>(problem.horizon, Control(level, level, 0.0)), true, {}});
  }
  for (int r = 0; r < options.random_starts; ++r) {
    starts.push_back({"random " + std::to_string(r + 1), random_piecewise_controls(problem, r), true, {}});
  }
  if (!options.straight_line_start && !options.carried_line_start) return starts;
  Start line{"straight line", std::vector<Control>(problem.horizon, Control::Zero()), true, {}};
  const int n = problem.horizon;
  for (int k = 0; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    line.states.push_back((1.0 - s) * problem.x0 + s * problem.cost.x_des);
  }
  if (options.straight_line_start) starts.push_back(line);
  if (options.carried_line_start) {
    line.label = "carried straight line";
    line.carry_states = true;
    starts.push_back(std::move(line));
  }
  return starts;
}

std::vector<ActuatorSet> other_sets(ActuatorSet set) {
  std::vector<ActuatorSet> others;
  for (ActuatorSet s : {ActuatorSet::kHybrid, ActuatorSet::kMotorOnly, ActuatorSet::kPneumaticOnly}) {
    if (s != set) others.push_back(s);
  }
  return others;
}

// A finished start of the requested set, kept for the mode-schedule polish.
struct Candidate {
  std::size_t index = 0;
  std::string label;
  double cost = 0.0;
  std::vector<Control> controls;
  std::vector<State> states;  // non-empty: the polish's first schedule is theirs, not the hard rollout's
};

// The requested set's finished starts, the best so far, and the anytime publication,
// guarded for the solving threads.
class Outcome {
 public:
  Outcome(const PlanHooks& hooks, Clock::time_point start) : hooks_(hooks), start_(start) {}

  // Slot `index` (the listed order) finished with `solved`.
  void finish(std::size_t index, const std::string& label, Solved&& solved) {
    std::lock_guard<std::mutex> lock(mutex_);
    IlqgResult& r = solved.result;
    if (!fold_stop(r, &result_)) return;
    result_.starts.push_back({label, r.cost, solved.iterations, r.termination, std::move(solved.stages), {}});
    if (usable(r)) candidates_.push_back({index, label, r.cost, r.plan.controls, {}});
    for (SmoothStage& stage : solved.smooth_stages) {
      char suffix[48];
      std::snprintf(suffix, sizeof suffix, " (smooth %g)", stage.width);
      smooth_candidates_[stage.width].push_back(
          {index, label + suffix, stage.cost, std::move(stage.controls), std::move(stage.states)});
    }
    if (have_best_ && !beats(r, index, result_.best, best_index_)) return;
    // A tie taken for the listed order keeps the result independent of which thread
    // finished first, but is no improvement to publish.
    const bool improves = !have_best_ || usable(r) != usable(result_.best) || r.cost < result_.best.cost;
    have_best_ = true;
    best_index_ = index;
    result_.best = std::move(r);
    result_.best_start = label;
    if (improves && hooks_.on_improvement) {
      result_.total_ms = ms_since(start_);
      hooks_.on_improvement(result_);
    }
  }

  // The `count` cheapest finished starts under the requested law and the
  // `smooth_count` cheapest last smooth stages (under their own law), listed order
  // breaking ties, one per distinct cost: starts that converged to the same plan are
  // polished once. Each stage is polished from its hard-law rollout's schedule and,
  // with `own_modes`, also from its own states' schedule (labelled "; own modes").
  std::vector<Candidate> cheapest(std::size_t count, std::size_t smooth_count, bool own_modes) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Candidate> chosen = take_cheapest(&candidates_, count);
    for (auto& [width, stages] : smooth_candidates_) {
      for (Candidate& c : take_cheapest(&stages, smooth_count)) {
        chosen.push_back({c.index, c.label, c.cost, c.controls, {}});
        if (!own_modes || c.states.empty()) continue;
        c.label.insert(c.label.size() - 1, "; own modes");
        chosen.push_back(std::move(c));
      }
    }
    return chosen;
  }

  // The best usable plan so far, or null (read between phases, when no start runs).
  const IlqgResult* best_usable() {
    std::lock_guard<std::mutex> lock(mutex_);
    return have_best_ && usable(result_.best) ? &result_.best : nullptr;
  }

  PlanResult take() {
    result_.total_ms = ms_since(start_);
    return std::move(result_);
  }

 private:
  const PlanHooks& hooks_;
  const Clock::time_point start_;
  std::mutex mutex_;
  PlanResult result_;
  bool have_best_ = false;
  std::size_t best_index_ = 0;
  std::vector<Candidate> candidates_;
  std::map<double, std::vector<Candidate>, std::greater<double>> smooth_candidates_;  // by width, widest first

  static std::vector<Candidate> take_cheapest(std::vector<Candidate>* from, std::size_t count) {
    std::sort(from->begin(), from->end(), [](const Candidate& a, const Candidate& b) {
      return a.cost < b.cost || (a.cost == b.cost && a.index < b.index);
    });
    std::vector<Candidate> chosen;
    for (Candidate& c : *from) {
      if (chosen.size() == count) break;
      if (!chosen.empty() && std::abs(c.cost - chosen.back().cost) <= 1e-9 * std::abs(c.cost)) continue;
      chosen.push_back(std::move(c));
    }
    return chosen;
  }
};

IlqgOptions with_hooks(const EscapeOptions& options, const PlanHooks& hooks,
                       Clock::time_point start, const std::string& label) {
  IlqgOptions ilqg = options.ilqg;
  // A solve shares its derivatives and trials with an idle core of the plan's pool
  // (the tail of a plan, when fewer solves than workers are left); the plan is the same.
  if (!ilqg.pool) ilqg.pool = &hooks.pool_to_use();
  if (options.budget_ms > 0.0) {
    ilqg.deadline = std::min(ilqg.deadline, start + std::chrono::duration_cast<Clock::duration>(
                                                        std::chrono::duration<double, std::milli>(options.budget_ms)));
  }
  if (hooks.on_progress) {
    ilqg.on_iteration = [&hooks, label](int iteration, double cost) { hooks.on_progress(label, iteration, cost); };
  }
  return ilqg;
}

PlanResult single_start(const DynamicsModel& dynamics, const OptimalControlProblem& problem,
                        SlackLaw law, double width, const EscapeOptions& options,
                        const PlanHooks& hooks, Clock::time_point start) {
  Outcome outcome(hooks, start);
  std::unique_ptr<DynamicsModel> copy = dynamics.clone_model();
  copy->set_slack(law, width);
  Solved solved;
  solved.result = solve_ilqg(*copy, problem, std::vector<Control>(problem.horizon, Control::Zero()),
                             with_hooks(options, hooks, start, "zero"));
  solved.iterations = solved.result.iterations;
  outcome.finish(0, "zero", std::move(solved));
  return outcome.take();
}

// Marks a polish done however its task ends (PolishPaths: those after it wait).
struct PathsDone {
  PolishPaths& paths;
  int polish;
  ~PathsDone() { paths.done(polish); }
};

// One candidate polished over mode schedules on the reference model, then one
// hard-law solve of the back-end from the polish's controls, which gives the plan its
// gains (and may descend further). That solve can leave the schedule's edge, and
// the rollout's own schedule is then a new start: polished again while the cost falls
// (at most `rounds` polishes). A polish that `stop` ends is the last.
Solved polish_candidate(const DynamicsModel& dynamics, const AnalyticDynamics& reference,
                        const OptimalControlProblem& problem, const Candidate& candidate,
                        const SchedulePolishOptions& polish, int rounds, const IlqgOptions& ilqg,
                        PolishMemo* memo, const PolishStop& stop) {
  SchedulePolishOptions options = polish;
  options.solve.ilqg.deadline = ilqg.deadline;
  options.solve.ilqg.cancel = ilqg.cancel;
  options.solve.ilqg.on_iteration = ilqg.on_iteration;
  options.solve.ilqg.pool = ilqg.pool;  // pairs of neighbours while a core idles
  std::unique_ptr<DynamicsModel> hard = dynamics.clone_model();
  hard->set_slack(SlackLaw::kHard, 0.0);
  Solved solved;
  std::vector<Control> controls = candidate.controls;
  for (int round = 0; round < rounds; ++round) {
    // An own-modes stage starts from its states' schedule, later rounds from the
    // hard-law rollout of the finishing solve's plan.
    PolishStop in_round;
    if (stop) {
      in_round = [&, round](const PolishPoint& p) {
        return stop({p.schedule, p.cost, p.solves_left, rounds - round - 1});
      };
    }
    const SchedulePolishResult polished =
        round == 0 && !candidate.states.empty()
            ? polish_schedule(reference, problem, controls, hard_schedule(reference.parameters(), candidate.states),
                              options, memo, in_round)
            : polish_schedule(reference, problem, controls, options, memo, in_round);
    IlqgResult r = solve_ilqg(*hard, problem, polished.controls, ilqg);
    solved.iterations += polished.iterations + r.iterations;
    solved.polish_exhausted |= polished.exhausted;
    if (round > 0 && !(usable(r) && r.cost < solved.result.cost * (1.0 - 1e-9))) break;
    solved.result = std::move(r);
    if (polished.joined || !usable(solved.result) || stopped(solved.result)) break;
    controls = solved.result.plan.controls;
  }
  return solved;
}

// The candidates without the own-modes stages whose states' schedule is their
// controls' hard-law rollout's (the same polish as the stage's other candidate).
std::vector<Candidate> distinct_first_schedules(const AnalyticDynamics& reference, const OptimalControlProblem& problem,
                                                std::vector<Candidate> candidates) {
  AnalyticDynamics hard = reference;
  hard.set_slack(SlackLaw::kHard, 0.0);
  std::erase_if(candidates, [&](const Candidate& c) {
    return !c.states.empty() && hard_schedule(hard.parameters(), c.states) ==
                                    hard_schedule(hard.parameters(), rollout(hard, problem.x0, c.controls));
  });
  return candidates;
}

// A stage that went on from the best plan: listed as `label` (unless a stop ended the
// plan) and made the best, published as an improvement, when cheaper.
void keep_if_cheaper(IlqgResult r, int iterations, const std::string& label, const PlanHooks& hooks,
                     Clock::time_point start, PlanResult* result) {
  result->total_ms = ms_since(start);
  if (!fold_stop(r, result)) return;
  result->starts.push_back({label, r.cost, iterations, r.termination, {}, {}});
  if (!usable(r) || !(r.cost < result->best.cost)) return;
  result->best = std::move(r);
  result->best_start = label;
  if (hooks.on_improvement) hooks.on_improvement(*result);
}

// The best plan, when the cheapest polish (or the one it joined) ran out of solves,
// polished on from its controls with EscapeOptions::extended_polish_solves per round,
// reported as "extended <its label>" and kept only when cheaper.
void extend_best_polish(const DynamicsModel& dynamics, const AnalyticDynamics& reference,
                        const OptimalControlProblem& problem, const EscapeOptions& options,
                        const PlanHooks& hooks, Clock::time_point start, PolishMemo* memo, PlanResult* result) {
  if (options.extended_polish_solves <= 0 || result->cancelled || result->budget_exhausted) return;
  SchedulePolishOptions polish = options.mode_polish;
  polish.max_solves = options.extended_polish_solves;
  const std::string label = "extended " + result->best_start;
  const Candidate best{0, label, result->best.cost, result->best.plan.controls, {}};
  Solved extended = polish_candidate(dynamics, reference, problem, best, polish, options.polish_rounds,
                                     with_hooks(options, hooks, start, label), memo, {});
  keep_if_cheaper(std::move(extended.result), extended.iterations, label, hooks, start, result);
}

// The last stage under the hard law: the cheapest distinct starts polished at once on
// the pool (the best plan's basin is not always the best known's), each reported as
// "mode polish of <start>" and kept only when cheaper than the best so far. Back-ends
// without a reference model are not polished.
void polish_cheapest(const DynamicsModel& dynamics, const OptimalControlProblem& problem,
                     std::vector<Candidate> chosen, const EscapeOptions& options,
                     const PlanHooks& hooks, ThreadPool& pool, Clock::time_point start, PlanResult* result) {
  const std::optional<ReferencePlant> plant = dynamics.reference_plant();
  if (!plant || chosen.empty() || result->cancelled || result->budget_exhausted || !usable(result->best)) return;
  const AnalyticDynamics reference(plant->parameters, plant->scheme, plant->dt);
  const std::vector<Candidate> candidates = distinct_first_schedules(reference, problem, std::move(chosen));
  PolishMemo memo(reference, problem);
  PolishMemo* const shared = options.share_polish_solves ? &memo : nullptr;
  PolishPaths paths(static_cast<int>(candidates.size()), &pool);
  auto label_of = [&](std::size_t k) { return "mode polish of " + candidates[k].label; };
  std::vector<Solved> polished(candidates.size());
  std::mutex mutex;  // the anytime publication of a polish that beats the best so far
  double published = result->best.cost;
  {
    TaskGroup group(pool);
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      group.run([&, k] {
        const int index = static_cast<int>(k);
        const PathsDone finished{paths, index};
        PolishStop stop;
        if (options.join_polish_paths) {
          stop = [&, index](const PolishPoint& p) { return paths.join(index, p) >= 0; };
        }
        const std::string label = label_of(k);
        polished[k] = polish_candidate(dynamics, reference, problem, candidates[k], options.mode_polish,
                                       options.polish_rounds, with_hooks(options, hooks, start, label), shared, stop);
        const IlqgResult& r = polished[k].result;
        std::lock_guard<std::mutex> lock(mutex);
        if (!hooks.on_improvement || !usable(r) || !(r.cost < published)) return;
        published = r.cost;
        PlanResult so_far = *result;
        so_far.starts.push_back({label, r.cost, polished[k].iterations, r.termination, {}, {}});
        so_far.best = r;
        so_far.best_start = label;
        so_far.total_ms = ms_since(start);
        hooks.on_improvement(so_far);
      });
    }
    group.wait();
  }
  // Kept in the candidates' order, whatever order the polishes finished in.
  double cheapest = std::numeric_limits<double>::infinity();  // of the polishes
  bool cheapest_exhausted = false;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    IlqgResult& r = polished[k].result;
    if (!fold_stop(r, result)) continue;
    const std::string label = label_of(k);
    const int joined = paths.joined(static_cast<int>(k));
    result->starts.push_back({label, r.cost, polished[k].iterations, r.termination, {},
                              joined >= 0 ? label_of(static_cast<std::size_t>(joined)) : ""});
    if (!usable(r)) continue;
    if (r.cost < cheapest) {
      // A joined polish's search went on in the polish it joined (and so on).
      int path = static_cast<int>(k);
      while (paths.joined(path) >= 0) path = paths.joined(path);
      cheapest = r.cost;
      cheapest_exhausted = polished[k].polish_exhausted || polished[static_cast<std::size_t>(path)].polish_exhausted;
    }
    if (!(r.cost < result->best.cost)) continue;
    result->best = std::move(r);
    result->best_start = label;
  }
  // The cheapest polish is the best plan, or (when it found nothing cheaper than its
  // start) ends at its cost: either way its budget may have cut the best plan short.
  if (cheapest_exhausted && cheapest <= result->best.cost * (1.0 + 1e-9)) {
    extend_best_polish(dynamics, reference, problem, options, hooks, start, shared, result);
  }
}

// The labels of the starts from another set's phase-one best and from its whole plan.
std::string cross_label(ActuatorSet other) { return "from " + std::string(to_string(other)); }
std::string whole_plan_label(ActuatorSet other) { return "from the " + std::string(to_string(other)) + " plan"; }

// One actuator set's part of a plan: its problem, its own starts and their outcome.
struct SetSearch {
  OptimalControlProblem problem;
  std::vector<Start> starts;
  std::unique_ptr<Outcome> outcome;
};

std::size_t index_of(const std::vector<SetSearch>& sets, ActuatorSet set) {
  std::size_t i = 0;
  while (sets[i].problem.actuators != set) ++i;
  return i;
}

// Phase one: every basic start of every set, all at once on the pool.
void run_basic_starts(const DynamicsModel& dynamics, SlackLaw law, double width, const EscapeOptions& options,
                      const PlanHooks& hooks, ThreadPool& pool, Clock::time_point start,
                      std::vector<SetSearch>& sets) {
  TaskGroup group(pool);
  for (std::size_t i = 0; i < sets.size(); ++i) {
    for (std::size_t k = 0; k < sets[i].starts.size(); ++k) {
      group.run([&, i, k] {
        const Start& st = sets[i].starts[k];
        const std::string shown = i == 0 ? st.label : std::string(to_string(sets[i].problem.actuators)) + " " + st.label;
        sets[i].outcome->finish(k, st.label, solve_with_continuation(dynamics, sets[i].problem, law, width, options,
                                                                      with_hooks(options, hooks, start, shown), st));
      });
    }
  }
  group.wait();
}

// Phase two: each set in `finishing` started from every other set's phase-one best,
// projected onto its mask, listed after its own starts in other_sets' order.
void run_cross_starts(const DynamicsModel& dynamics, SlackLaw law, double width, const EscapeOptions& options,
                      const PlanHooks& hooks, ThreadPool& pool, Clock::time_point start,
                      const std::vector<std::size_t>& finishing, std::vector<SetSearch>& sets) {
  // Copied before any cross start finishes: a set's best moves on in this phase.
  std::vector<std::optional<std::vector<Control>>> phase_one(sets.size());
  for (std::size_t i = 0; i < sets.size(); ++i) {
    if (const IlqgResult* best = sets[i].outcome->best_usable()) phase_one[i] = best->plan.controls;
  }
  TaskGroup group(pool);
  for (std::size_t i : finishing) {
    const std::vector<ActuatorSet> others = other_sets(sets[i].problem.actuators);
    for (std::size_t s = 0; s < others.size(); ++s) {
      const std::size_t o = index_of(sets, others[s]);
      if (!phase_one[o]) continue;  // cancelled, or no usable plan
      group.run([&, i, s, o] {
        const ActuatorSet set = sets[i].problem.actuators;
        Start warm{cross_label(sets[o].problem.actuators), {}, false, {}};
        for (const Control& u : *phase_one[o]) warm.controls.push_back(apply_mask(set, u));
        const std::string shown = i == 0 ? warm.label : std::string(to_string(set)) + " " + warm.label;
        sets[i].outcome->finish(sets[i].starts.size() + s, warm.label,
                                solve_with_continuation(dynamics, sets[i].problem, law, width, options,
                                                        with_hooks(options, hooks, start, shown), warm));
      });
    }
  }
  group.wait();
}

// Under a smooth law: the best plan solved on from its controls
// (EscapeOptions::smooth_finish_iterations), reported as "finish of <start>" and kept
// only when cheaper.
void finish_smooth(const DynamicsModel& dynamics, const OptimalControlProblem& problem, SlackLaw law,
                   double width, const EscapeOptions& options, const PlanHooks& hooks,
                   Clock::time_point start, PlanResult* result) {
  if (options.smooth_finish_iterations <= 0 || result->cancelled || result->budget_exhausted ||
      !usable(result->best)) {
    return;
  }
  const std::string label = "finish of " + result->best_start;
  std::unique_ptr<DynamicsModel> copy = dynamics.clone_model();
  copy->set_slack(law, width);
  IlqgOptions ilqg = with_hooks(options, hooks, start, label);
  ilqg.max_iterations = options.smooth_finish_iterations;
  ilqg.cost_test_needs_full_step_model = true;
  IlqgResult r = solve_ilqg(*copy, problem, result->best.plan.controls, ilqg);
  const int iterations = r.iterations;
  keep_if_cheaper(std::move(r), iterations, label, hooks, start, result);
}

// The set's result, its starts in their listed order whatever order they finished
// in, and under the hard law its cheapest candidates polished (under a smooth law its
// best finished).
PlanResult finish_set(const DynamicsModel& dynamics, SlackLaw law, double width, const EscapeOptions& options,
                      const PlanHooks& hooks, ThreadPool& pool, Clock::time_point start,
                      const std::vector<std::string>& listed, SetSearch& set) {
  std::vector<Candidate> candidates =
      law == SlackLaw::kHard && options.mode_polish.enabled
          ? set.outcome->cheapest(options.polished_starts, options.polished_smooth_stages,
                                  options.polish_stages_from_own_modes)
          : std::vector<Candidate>{};
  PlanResult result = set.outcome->take();
  std::vector<StartReport> ordered;
  for (const std::string& label : listed) {
    for (const StartReport& r : result.starts) if (r.label == label) ordered.push_back(r);
  }
  result.starts = std::move(ordered);
  if (!candidates.empty()) {
    polish_cheapest(dynamics, set.problem, std::move(candidates), options, hooks, pool, start, &result);
    result.total_ms = ms_since(start);
  }
  if (law != SlackLaw::kHard) finish_smooth(dynamics, set.problem, law, width, options, hooks, start, &result);
  return result;
}

std::vector<std::string> listed_labels(const SetSearch& set, bool with_whole_plans) {
  std::vector<std::string> labels;
  for (const Start& s : set.starts) labels.push_back(s.label);
  for (ActuatorSet other : other_sets(set.problem.actuators)) labels.push_back(cross_label(other));
  if (!with_whole_plans) return labels;
  for (ActuatorSet other : other_sets(set.problem.actuators)) labels.push_back(whole_plan_label(other));
  return labels;
}

}  // namespace

// Phase one runs every basic start of the requested set and, for the cross warm
// starts, of the two other sets, all at once on the pool. Phase two starts the
// requested set from each other set's phase-one best, projected onto its mask. A
// hybrid request also finishes the two single sets exactly as their own plans would
// (phase two and polish), and starts the hybrid from those whole plans: the hybrid's
// plan then costs at most what either single set's plan costs (its ILQG descends from
// that cost, and the polish keeps only what is cheaper).
PlanResult plan_best(const DynamicsModel& dynamics, const OptimalControlProblem& problem,
                     SlackLaw law, double width, const EscapeOptions& options,
                     const PlanHooks& hooks) {
  const Clock::time_point start = Clock::now();
  if (!options.enabled) return single_start(dynamics, problem, law, width, options, hooks, start);
  ThreadPool& pool = hooks.pool_to_use();
  PlanHooks quiet;  // the other sets' outcomes publish nothing; their progress shows
  quiet.on_progress = hooks.on_progress;
  std::vector<ActuatorSet> order{problem.actuators};
  if (options.cross_warm_starts) for (ActuatorSet other : other_sets(problem.actuators)) order.push_back(other);
  std::vector<SetSearch> sets(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    sets[i].problem = problem;
    sets[i].problem.actuators = order[i];
    sets[i].starts = basic_starts(sets[i].problem, options);
    sets[i].outcome = std::make_unique<Outcome>(i == 0 ? hooks : quiet, start);
  }
  const bool whole_plans = problem.actuators == ActuatorSet::kHybrid && order.size() == 3;
  std::vector<std::size_t> finishing{0};
  if (whole_plans) finishing = {0, 1, 2};
  run_basic_starts(dynamics, law, width, options, hooks, pool, start, sets);
  if (options.cross_warm_starts) run_cross_starts(dynamics, law, width, options, hooks, pool, start, finishing, sets);
  std::vector<PlanResult> singles;
  if (whole_plans) {
    for (std::size_t i = 1; i < sets.size(); ++i) {
      singles.push_back(finish_set(dynamics, law, width, options, quiet, pool, start, listed_labels(sets[i], false), sets[i]));
    }
    TaskGroup group(pool);
    for (std::size_t s = 0; s < singles.size(); ++s) {
      if (singles[s].cancelled || !usable(singles[s].best)) continue;
      group.run([&, s] {
        Start warm{whole_plan_label(sets[s + 1].problem.actuators), singles[s].best.plan.controls, false, {}};
        // Listed after the own starts and the cross starts (one per single set).
        sets[0].outcome->finish(sets[0].starts.size() + singles.size() + s, warm.label,
                                solve_with_continuation(dynamics, problem, law, width, options,
                                                        with_hooks(options, hooks, start, warm.label), warm));
      });
    }
    group.wait();
  }
  PlanResult result = finish_set(dynamics, law, width, options, hooks, pool, start, listed_labels(sets[0], whole_plans), sets[0]);
  for (const PlanResult& single : singles) {
    result.cancelled |= single.cancelled;
    result.budget_exhausted |= single.budget_exhausted;
  }
  return result;
}

}  // namespace has
