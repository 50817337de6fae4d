#include "certify/mode_polish.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <stdexcept>

#include "model/string_margins.h"

namespace has {
namespace {

// A contiguous run of knots [first, last] of one muscle to flip, and how promising it
// is (lower first).
struct FlipRun {
  int muscle = 0;
  int first = 0, last = 0;
  double priority = 0.0;
};

double margin_of(const PlantParameters& p, int muscle, const State& x) {
  return string_margins(p, x)[muscle];
}

// Rows of the schedule (ipopt_solve.h) at their bound with a non-zero multiplier: the
// optimum presses against the switch there. Most promising of all (priority < 0, the
// harder the press the earlier).
void add_active_runs(const TranscriptionProblem& problem, const ModeSchedule& modes,
                     const StageSolution& solution, double tolerance, std::vector<FlipRun>* runs) {
  const int N = problem.horizon;
  const std::vector<double>& lambda = solution.multipliers.lambda;
  if (static_cast<int>(lambda.size()) != N * kStateDim + 2 * (N - 1)) return;
  for (int muscle = 0; muscle < 2; ++muscle) {
    FlipRun run{muscle, -1, -1, 0.0};
    for (int k = 1; k <= N; ++k) {
      bool active = false;
      double push = 0.0;
      if (k < N) {
        const double bound = modes.taut[k][muscle] ? kModeMargin : -kModeMargin;
        push = std::abs(lambda[N * kStateDim + 2 * (k - 1) + muscle]);
        active = std::abs(margin_of(problem.plant, muscle, solution.point.states[k]) - bound) <
                     tolerance && push > 1e-10;
      }
      if (active) {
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

// Each switch of the schedule moved `shift` knots earlier or later: the discrete
// switching times, which no multiplier prices. The nearer the flipped knots' margins
// are to zero, the more promising.
void add_switch_shifts(const TranscriptionProblem& problem, const ModeSchedule& modes,
                       const StageSolution& solution, int shift, std::vector<FlipRun>* runs) {
  const int N = problem.horizon;
  auto priority = [&](int muscle, int first, int last) {
    double sum = 0.0;
    for (int k = first; k <= last; ++k) sum += std::abs(margin_of(problem.plant, muscle, solution.point.states[k]));
    return sum;
  };
  for (int muscle = 0; muscle < 2; ++muscle) {
    for (int k = 2; k < N; ++k) {
      if (modes.taut[k][muscle] == modes.taut[k - 1][muscle]) continue;
      const int earlier = std::max(1, k - shift);  // knots earlier..k-1 take knot k's mode
      runs->push_back({muscle, earlier, k - 1, priority(muscle, earlier, k - 1)});
      const int later = std::min(N - 1, k + shift - 1);  // knots k..later take k-1's mode
      runs->push_back({muscle, k, later, priority(muscle, k, later)});
    }
  }
}

std::vector<FlipRun> flip_candidates(const TranscriptionProblem& problem, const ModeSchedule& modes,
                                     const StageSolution& solution, double tolerance) {
  std::vector<FlipRun> runs;
  add_active_runs(problem, modes, solution, tolerance, &runs);
  add_switch_shifts(problem, modes, solution, 1, &runs);
  std::stable_sort(runs.begin(), runs.end(),
                   [](const FlipRun& a, const FlipRun& b) { return a.priority < b.priority; });
  return runs;
}

ModeSchedule flipped(ModeSchedule modes, const FlipRun& run) {
  for (int k = run.first; k <= run.last; ++k) {
    modes.taut[k][run.muscle] = !modes.taut[k][run.muscle];
  }
  return modes;
}

double rerolled_cost(const TranscriptionProblem& problem, const std::vector<Control>& controls) {
  return transcription_cost(problem, roll_out(problem, problem.plant, controls), controls);
}

// The schedule being improved: its last solve and that solve's re-rolled cost.
struct Incumbent {
  ModeSchedule modes;
  StageSolution solution;
  double cost = 0.0;
};

}  // namespace

ModeSchedule hard_mode_schedule(const TranscriptionProblem& problem,
                                const std::vector<State>& states) {
  ModeSchedule modes;
  modes.taut.resize(problem.horizon);
  for (int k = 0; k < problem.horizon; ++k) {
    for (int muscle = 0; muscle < 2; ++muscle) {
      modes.taut[k][muscle] = margin_of(problem.plant, muscle, states[k]) >= 0.0;
    }
  }
  return modes;
}

ModePolishResult polish_mode_schedule(const TranscriptionProblem& problem,
                                      const std::vector<Control>& controls,
                                      const ModePolishOptions& options) {
  if (problem.plant.slack != SlackLaw::kHard) {
    throw std::invalid_argument("polish_mode_schedule: the problem's slack law is not the hard one");
  }
  const auto begin = std::chrono::steady_clock::now();
  ModePolishResult result;
  result.controls = controls;
  result.given_cost = result.cost = rerolled_cost(problem, controls);
  result.status = "given";
  result.kkt = {NAN, NAN, NAN};  // not known for the given controls
  const Multipliers local;  // a warm solve without multipliers: a local polish
  const TranscriptionGuess start{roll_out(problem, problem.plant, controls), controls};
  // Solves `modes` from `guess`; keeps it as the result when it is the cheapest so far.
  auto solve = [&](const ModeSchedule& modes, const TranscriptionGuess& guess) {
    Incumbent tried{modes, solve_transcription(problem, problem.plant, guess, options.solve,
                                               &local, &modes),
                    0.0};
    ++result.solves;
    result.iterations += tried.solution.iterations;
    tried.cost = rerolled_cost(problem, tried.solution.point.controls);
    if (!std::isfinite(tried.cost)) tried.cost = INFINITY;
    if (tried.cost < result.cost) {
      result.cost = tried.cost;
      result.controls = tried.solution.point.controls;
      result.kkt = tried.solution.kkt;
      result.status = tried.solution.status;
    }
    return tried;
  };
  Incumbent incumbent = solve(hard_mode_schedule(problem, start.states), start);
  std::set<std::vector<std::array<bool, 2>>> visited = {incumbent.modes.taut};
  bool searched = false;  // the last scan solved every neighbour, none cheaper
  while (result.solves < options.max_solves) {
    bool moved = false;
    const std::vector<FlipRun> runs =
        flip_candidates(problem, incumbent.modes, incumbent.solution, options.active_tolerance);
    std::size_t next = 0;
    for (; next < runs.size(); ++next) {
      const FlipRun& run = runs[next];
      if (result.solves >= options.max_solves) break;
      ModeSchedule neighbour = flipped(incumbent.modes, run);
      if (!visited.insert(neighbour.taut).second) continue;  // e.g. undoing the last flip
      Incumbent tried = solve(neighbour, incumbent.solution.point);
      if (tried.cost < incumbent.cost * (1.0 - 1e-9)) {
        incumbent = std::move(tried);
        ++result.flips_kept;
        moved = true;
        break;
      }
    }
    if (!moved) {
      searched = next >= runs.size();
      break;
    }
  }
  result.exhausted = !searched;
  result.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  return result;
}

}  // namespace has
