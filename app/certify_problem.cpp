#include "app/certify_problem.h"

#include <chrono>

namespace has {

TranscriptionProblem make_transcription_problem(const Scenario& scenario, const mjModel* m) {
  TranscriptionProblem problem;
  problem.x0 = scenario.x0;
  problem.x_des = scenario.x_des;
  problem.Wx = scenario.Wx;
  problem.Wu = scenario.Wu;
  problem.dt = scenario.dt;
  problem.horizon = scenario.horizon_steps();
  problem.bounds = read_control_bounds(m);
  problem.actuators = scenario.actuators;
  problem.plant = planning_parameters(scenario, m);
  problem.scheme = scenario.backend == Backend::kMujoco ? DiscreteScheme::kMujocoEuler : scenario.scheme;
  return problem;
}

std::string_view certificate_model_name(const TranscriptionProblem& problem) {
  return problem.scheme == DiscreteScheme::kMujocoEuler ? "reference, mujoco scheme"
                                                         : "reference, euler scheme";
}

CertifyOutcome run_certify(const Scenario& scenario, const mjModel* m, const EscapeOptions& escape,
                           const CertifyOptions& options) {
  using Clock = std::chrono::steady_clock;
  CertifyOutcome outcome;
  const Clock::time_point plan_start = Clock::now();
  outcome.plan = run_plan(scenario, m, escape);
  const Clock::time_point certify_start = Clock::now();
  outcome.problem = make_transcription_problem(scenario, m);
  outcome.certificate = certify(outcome.problem, &outcome.plan.result.best.plan.controls, options);
  const Clock::time_point end = Clock::now();
  outcome.plan_ms = std::chrono::duration<double, std::milli>(certify_start - plan_start).count();
  outcome.certify_ms = std::chrono::duration<double, std::milli>(end - certify_start).count();
  return outcome;
}

double certificate_gap(const CertifyResult& certificate) {
  return certificate.ilqg_cost / certificate.best_cost - 1.0;
}

}  // namespace has
