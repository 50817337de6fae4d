#include "certify/certificate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "certify/polish_sources.h"
#include "certify/reduced_gradient.h"

namespace has {
namespace {

struct Stage {
  PlantParameters plant;
  const SolveSettings* settings;
  std::string law;  // "smooth 0.05", ..., "hard"
};

std::string law_name(const PlantParameters& plant) {
  if (plant.slack == SlackLaw::kHard) return "hard";
  char text[40];
  std::snprintf(text, sizeof text, "smooth %g", plant.slack_width);
  return text;
}

// The continuation: the smooth widths above the requested one, then the request.
std::vector<Stage> continuation(const TranscriptionProblem& problem, const CertifyOptions& options) {
  std::vector<Stage> stages;
  const bool smooth = problem.plant.slack == SlackLaw::kSmooth;
  for (double width : options.continuation_widths) {
    if (smooth && width <= problem.plant.slack_width) continue;
    PlantParameters plant = problem.plant;
    plant.slack = SlackLaw::kSmooth;
    plant.slack_width = width;
    stages.push_back({plant, &options.stage, law_name(plant)});
  }
  stages.push_back({problem.plant, &options.final_stage, law_name(problem.plant)});
  return stages;
}

double max_defect(const TranscriptionProblem& problem, const TranscriptionGuess& point) {
  double worst = 0.0;
  for (int k = 0; k < problem.horizon; ++k) {
    const State next = discrete_step(problem.plant, problem.scheme, problem.dt, point.states[k],
                                     point.controls[k]);
    worst = std::max(worst, (point.states[k + 1] - next).cwiseAbs().maxCoeff());
  }
  return worst;
}

double honest_cost(const TranscriptionProblem& problem, const std::vector<Control>& controls) {
  return transcription_cost(problem, roll_out(problem, problem.plant, controls), controls);
}

struct StartRun {
  CertifyStart report;
  StageSolution first;                  // the first stage's output
  StageSolution kept;                   // the cheapest stage output (re-rolled cost)
};

// Two first-stage optima this alike are one point: the later start stops there.
// Deliberately strict: the same wide-flag optimum reached from two starts often
// differs by 1e-4 in its controls (flat directions such as a valve whose string is
// slack), and those small differences end in different points after the hard-flag
// stage, on which IPOPT cycles; merging them (tried at 1e-6 in cost, 1e-3 in
// controls) halved the time but lost 2 % on Case 1 pneumatic.
constexpr double kSameObjective = 1e-9;
constexpr double kSameControls = 1e-5;

bool same_optimum(const StageSolution& a, const StageSolution& b) {
  if (a.point.controls.size() != b.point.controls.size()) return false;
  const double scale = std::max(std::abs(a.objective), std::abs(b.objective));
  if (std::abs(a.objective - b.objective) > kSameObjective * scale) return false;
  for (std::size_t k = 0; k < a.point.controls.size(); ++k) {
    if ((a.point.controls[k] - b.point.controls[k]).cwiseAbs().maxCoeff() > kSameControls) return false;
  }
  return true;
}

// A later stage replaces the kept output unless it costs more than this (relative):
// on a tie the later one wins, its residuals being those of a narrower law.
constexpr double kStageTie = 1e-9;

// Keeps `solution` when its controls, re-rolled under the requested law, cost no more
// than what the start kept so far (up to the tie).
void keep_if_cheaper(const TranscriptionProblem& problem, StageSolution solution,
                     const std::string& law, StartRun* run) {
  const double cost = honest_cost(problem, solution.point.controls);
  if (!std::isfinite(cost)) return;
  if (!run->report.kept_stage.empty() && cost > run->report.cost * (1.0 + kStageTie)) return;
  run->report.cost = cost;
  run->report.kept_stage = law;
  run->report.ipopt_objective = solution.objective;
  run->report.status = solution.status;
  run->kept = std::move(solution);
}

// The continuation from one start. When its first stage lands where an earlier
// start's did, the rest is that start's (status "same as LABEL"). `seed`, when
// given, is an IPOPT optimum of another problem that is feasible here: a candidate
// before any stage runs.
StartRun run_start(const TranscriptionProblem& problem, const std::vector<Stage>& stages,
                   const LabelledStart& start, const std::vector<StartRun>& earlier,
                   const StageSolution* seed) {
  StartRun run;
  run.report.label = start.label;
  if (seed) keep_if_cheaper(problem, *seed, "sub-problem", &run);
  TranscriptionGuess point = start.guess;
  Multipliers multipliers;  // empty: the first stage of a warm start has none
  for (std::size_t s = 0; s < stages.size(); ++s) {
    const bool warm = s > 0 || start.warm;
    SolveSettings settings = *stages[s].settings;
    settings.hold_guess = s == 0 && start.warm;  // a plan already: a local check of it
    StageSolution solution = solve_transcription(problem, stages[s].plant, point, settings,
                                                 warm ? &multipliers : nullptr);
    multipliers = solution.multipliers;
    run.report.iterations += solution.iterations;
    run.report.ms += solution.ms;
    point = solution.point;
    if (s == 0 && stages.size() > 1) {
      run.first = solution;
      for (const StartRun& other : earlier) {
        if (other.first.point.controls.empty() || !same_optimum(other.first, run.first)) continue;
        const int iterations = run.report.iterations;
        const double ms = run.report.ms;
        run.report = other.report;
        run.report.label = start.label;
        run.report.iterations = iterations;
        run.report.ms = ms;
        run.report.status = "same as " + other.report.label;
        run.kept = other.kept;
        return run;
      }
    }
    keep_if_cheaper(problem, std::move(solution), stages[s].law, &run);
  }
  return run;
}

// The hybrid is never worse than either single set: their certified optima (zero
// where masked, so feasible here) become warm starts ("from motor", "from
// pneumatic") and, unchanged, candidates (the seeds, one per such start).
void add_cross_starts(const TranscriptionProblem& problem, const CertifyOptions& options,
                      std::vector<LabelledStart>* starts, std::vector<StageSolution>* seeds) {
  for (ActuatorSet single : {ActuatorSet::kMotorOnly, ActuatorSet::kPneumaticOnly}) {
    TranscriptionProblem sub = problem;
    sub.actuators = single;
    const CertifyResult sub_result = certify(sub, nullptr, options);
    if (sub_result.controls.empty()) continue;
    starts->push_back({"from " + std::string(to_string(single)),
                       {sub_result.states, sub_result.controls}, true});
    StageSolution seed;
    seed.point = {sub_result.states, sub_result.controls};
    seed.objective = sub_result.best_cost;
    seed.status = "sub-problem";
    seed.kkt = sub_result.kkt;
    seeds->push_back(std::move(seed));
  }
}

// The mode-schedule polish of the ILQG plan itself (not of IPOPT's output from it,
// which can be worse) and of the cheapest distinct other starts (polish_sources.h),
// appended to `runs` as starts of their own.
void polish_cheapest_runs(const TranscriptionProblem& problem, const CertifyOptions& options,
                          const std::vector<Control>* ilqg_controls,
                          std::vector<StartRun>* runs, CertifyResult* result) {
  std::vector<CertifyStart> reports;
  for (const StartRun& run : *runs) reports.push_back(run.report);
  // The run from the ILQG plan is the first start (certificate_starts.h).
  const std::size_t from_plan = ilqg_controls ? 0 : runs->size();
  std::vector<std::pair<std::string, const std::vector<Control>*>> chosen;
  if (ilqg_controls) chosen.push_back({"ilqg plan", ilqg_controls});
  const auto slots = static_cast<std::size_t>(std::max(options.polished_starts, 0));
  for (std::size_t i : cheapest_distinct_runs(reports, slots, from_plan)) {
    chosen.push_back({(*runs)[i].report.label, &(*runs)[i].kept.point.controls});
  }
  std::vector<StartRun> polished_runs;
  // The cheapest polish so far, listed or not, and whether its budget ended it.
  struct Cheapest {
    std::string label;
    double cost = std::numeric_limits<double>::infinity();
    std::vector<Control> controls;
    bool exhausted = false;
  } cheapest;
  const auto polish = [&](const std::string& label, const std::vector<Control>& controls, const ModePolishOptions& o) {
    const ModePolishResult polished = polish_mode_schedule(problem, controls, o);
    if (polished.cost < cheapest.cost) cheapest = {label, polished.cost, polished.controls, polished.exhausted};
    // One that found nothing cheaper ("given") is neither listed nor a candidate: its
    // controls are its source's (or the plan's, which the gap reports), and no solve
    // of its own gives them KKT residuals.
    if (polished.status == "given") return;
    StartRun run;
    run.report = {label, polished.cost, polished.cost, "hard, modes fixed",
                  polished.status, polished.iterations, polished.ms};
    run.kept.point = {roll_out(problem, problem.plant, polished.controls), polished.controls};
    run.kept.objective = polished.cost;
    run.kept.status = polished.status;
    run.kept.kkt = polished.kkt;
    result->starts.push_back(run.report);
    polished_runs.push_back(std::move(run));
  };
  for (const auto& [label, controls] : chosen) polish("modes of " + label, *controls, options.polish);
  if (cheapest.exhausted && options.extended_polish_solves > 0) {
    ModePolishOptions extended = options.polish;
    extended.max_solves = options.extended_polish_solves;
    const Cheapest from = cheapest;
    polish("extended " + from.label, from.controls, extended);
  }
  for (StartRun& run : polished_runs) runs->push_back(std::move(run));
}

// Fills the result's best from the cheapest start (by re-rolled cost).
void take_best(const TranscriptionProblem& problem, const std::vector<StartRun>& runs,
               CertifyResult* result) {
  std::size_t best = runs.size();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].report.kept_stage.empty()) continue;
    if (best == runs.size() || runs[i].report.cost < runs[best].report.cost) best = i;
  }
  if (best == runs.size()) return;
  const StageSolution& winner = runs[best].kept;
  result->best_cost = runs[best].report.cost;
  result->best_start = runs[best].report.label;
  result->controls = winner.point.controls;
  result->states = roll_out(problem, problem.plant, result->controls);
  result->kkt = winner.kkt;
  result->kkt_stage = runs[best].report.kept_stage;
  result->projected_gradient = projected_gradient_norm(problem, result->controls);
  result->max_constraint_violation = max_defect(problem, winner.point);
}

}  // namespace

CertifyResult certify(const TranscriptionProblem& problem,
                      const std::vector<Control>* ilqg_controls, const CertifyOptions& options) {
  if (const std::string problem_error = check_transcription_problem(problem); !problem_error.empty()) {
    throw std::invalid_argument("certify: " + problem_error);
  }
  const auto begin = std::chrono::steady_clock::now();
  const std::vector<Stage> stages = continuation(problem, options);
  // A start that is a plan already (ILQG's, the single sets' optima) is polished under
  // the requested law only: a continuation through wide smooth flags would lead it
  // into the basin the cold starts find anyway.
  const std::vector<Stage> polish = {stages.back()};
  std::vector<LabelledStart> starts = certificate_starts(problem, ilqg_controls, options.starts);
  const std::size_t first_cross = starts.size();
  std::vector<StageSolution> seeds;
  if (problem.actuators == ActuatorSet::kHybrid && options.cross_starts) {
    add_cross_starts(problem, options, &starts, &seeds);
  }
  CertifyResult result;
  std::vector<StartRun> runs;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const StageSolution* seed = i >= first_cross ? &seeds[i - first_cross] : nullptr;
    runs.push_back(run_start(problem, starts[i].warm ? polish : stages, starts[i], runs, seed));
    result.starts.push_back(runs.back().report);
  }
  if (options.mode_polish && problem.plant.slack == SlackLaw::kHard) {
    polish_cheapest_runs(problem, options, ilqg_controls, &runs, &result);
  }
  take_best(problem, runs, &result);
  if (ilqg_controls) {
    result.ilqg_cost = honest_cost(problem, *ilqg_controls);
  }
  result.total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  return result;
}

}  // namespace has
