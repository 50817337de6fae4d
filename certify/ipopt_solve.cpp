#include "certify/ipopt_solve.h"

#include <time.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include <IpIpoptApplication.hpp>

#include "certify/transcription_nlp.h"

namespace has {
namespace {

constexpr double kHeldBarrier = 1e-9;  // of the cost at the guess (SolveSettings::hold_guess)

}  // namespace

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

StageSolution solve_transcription(const TranscriptionProblem& problem,
                                  const PlantParameters& stage_plant,
                                  const TranscriptionGuess& guess, const SolveSettings& settings,
                                  const Multipliers* warm, const ModeSchedule* modes) {
  if (static_cast<int>(guess.controls.size()) != problem.horizon ||
      static_cast<int>(guess.states.size()) != problem.horizon + 1) {
    throw std::invalid_argument("solve_transcription: the guess does not match the horizon");
  }
  if (modes && static_cast<int>(modes->taut.size()) != problem.horizon) {
    throw std::invalid_argument("solve_transcription: the mode schedule does not match the horizon");
  }
  // Debian's sequential MUMPS keeps global state and is not known to be thread-safe:
  // concurrent callers (a benchmark's worker threads) take turns. The clocks start
  // once the turn has come, so waiting does not eat the cap.
  static std::mutex mumps;
  const std::lock_guard<std::mutex> one_solve_at_a_time(mumps);
  const auto start = std::chrono::steady_clock::now();
  const double cpu_deadline = thread_cpu_seconds() + settings.max_cpu_seconds;
  Ipopt::SmartPtr<TranscriptionNlp> nlp =
      new TranscriptionNlp(problem, stage_plant, guess, warm, modes, cpu_deadline);

  // No console journal and no ipopt.opt: the application stays silent.
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  Ipopt::OptionsList& options = *app->Options();
  options.SetStringValue("sb", "yes");
  options.SetIntegerValue("print_level", 0);
  options.SetStringValue("hessian_approximation", "exact");
  options.SetStringValue("linear_solver", "mumps");
  options.SetNumericValue("tol", settings.tol);
  options.SetNumericValue("constr_viol_tol", settings.constr_viol_tol);
  options.SetIntegerValue("max_iter", settings.max_iterations);
  options.SetStringValue("mu_strategy", "adaptive");
  if (warm) {
    const bool with_multipliers = !warm->lambda.empty();
    options.SetStringValue("warm_start_init_point", with_multipliers ? "yes" : "no");
    options.SetNumericValue("mu_init", 1e-6);
    const double cost = settings.hold_guess ? transcription_cost(problem, guess.states, guess.controls) : 0.0;
    if (std::isfinite(cost) && cost > 0.0) {
      options.SetNumericValue("obj_scaling_factor", 1.0 / cost);
      options.SetStringValue("mu_strategy", "monotone");
      options.SetNumericValue("mu_init", kHeldBarrier);
    }
    for (const char* push : {"bound_push", "bound_frac", "warm_start_bound_push",
                             "warm_start_bound_frac", "warm_start_slack_bound_push",
                             "warm_start_slack_bound_frac", "warm_start_mult_bound_push"}) {
      options.SetNumericValue(push, 1e-9);
    }
  }
  std::istringstream no_option_file;
  if (app->Initialize(no_option_file) != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("IPOPT could not be initialised");
  }
  app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
  StageSolution solution = nlp->solution();
  if (solution.point.controls.empty()) {  // IPOPT failed before finalize_solution
    solution.point = guess;
    solution.status = "ipopt_error";
  }
  solution.ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return solution;
}

}  // namespace has
