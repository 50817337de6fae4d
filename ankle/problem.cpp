#include "ankle/problem.h"

#include <cmath>

namespace has {

ControlBounds OptimalControlProblem::effective_bounds() const {
  ControlBounds box = bounds;
  for (int k = 0; k < kControlDim; ++k) {
    if (control_enabled(actuators, k)) continue;
    box.lower[k] = 0.0;
    box.upper[k] = 0.0;
  }
  return box;
}

engine::Problem<kStateDim, kControlDim> OptimalControlProblem::engine_problem() const {
  const ControlBounds box = effective_bounds();
  return {x0, horizon, &cost, box.lower, box.upper};
}

double tracking_rms(const OptimalControlProblem& problem, const std::vector<State>& states, int index) {
  double sum = 0.0;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const double e = states[k][index] - problem.cost.reference(static_cast<int>(k))[index];
    sum += e * e;
  }
  return states.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(states.size()));
}

double tracking_cost(const OptimalControlProblem& problem, const std::vector<State>& states) {
  double sum = 0.0;
  for (int k = 0; k + 1 < static_cast<int>(states.size()); ++k) sum += problem.cost.tracking_term(k, states[k]);
  return sum;
}

}  // namespace has
