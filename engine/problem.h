// One optimal control problem: reach x_des from x0 in `horizon` steps at minimum
// energy (paper Sec. IV-A), with the control box and an actuator mask.
#pragma once

#include "engine/quadratic_cost.h"
#include "model/actuator_set.h"
#include "model/plant_types.h"

namespace has {

struct OptimalControlProblem {
  State x0 = State::Zero();
  int horizon = 150;
  QuadraticCost cost;
  ControlBounds bounds;
  ActuatorSet actuators = ActuatorSet::kHybrid;

  // The box the solver works in: masked controls get the box [0, 0].
  ControlBounds effective_bounds() const;
};

}  // namespace has
