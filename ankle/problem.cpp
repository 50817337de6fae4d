#include "ankle/problem.h"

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

}  // namespace has
