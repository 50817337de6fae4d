#include "certify/transcription_problem.h"

#include <cmath>
#include <string>

namespace has {

ControlBounds TranscriptionProblem::effective_bounds() const {
  ControlBounds box = bounds;
  for (int j = 0; j < kControlDim; ++j) {
    if (!control_enabled(actuators, j)) box.lower[j] = box.upper[j] = 0.0;
  }
  return box;
}

std::string check_transcription_problem(const TranscriptionProblem& problem) {
  if (problem.horizon < 1) return "horizon must be at least one step";
  if (!(problem.dt > 0.0) || !std::isfinite(problem.dt)) return "dt must be positive and finite";
  if (!problem.x0.allFinite() || !problem.x_des.allFinite()) return "x0 and x_des must be finite";
  if (!problem.Wx.allFinite() || (problem.Wx.array() < 0.0).any()) return "Wx must be finite and >= 0";
  if (!problem.Wu.allFinite() || (problem.Wu.array() < 0.0).any()) return "Wu must be finite and >= 0";
  if ((problem.bounds.lower.array() > problem.bounds.upper.array()).any()) {
    return "control bounds: lower above upper";
  }
  return check_plant_parameters(problem.plant);
}

std::vector<State> roll_out(const TranscriptionProblem& problem, const PlantParameters& plant,
                            const std::vector<Control>& controls) {
  std::vector<State> states(controls.size() + 1);
  states[0] = problem.x0;
  for (std::size_t k = 0; k < controls.size(); ++k) {
    states[k + 1] = discrete_step(plant, problem.scheme, problem.dt, states[k], controls[k]);
  }
  return states;
}

double transcription_cost(const TranscriptionProblem& problem, const std::vector<State>& states,
                          const std::vector<Control>& controls) {
  double running = 0.0;
  for (const Control& u : controls) running += u.dot(problem.Wu.cwiseProduct(u));
  const State e = problem.x_des - states.back();
  return e.dot(problem.Wx.cwiseProduct(e)) + problem.dt * running;
}

}  // namespace has
