// One optimal control problem of the ankle: reach x_des from x0 in `horizon` steps at
// minimum energy (paper Sec. IV-A), or follow a reference x_ref on the way (a running
// state weight Wx_run), with the control box and an actuator mask.
#pragma once

#include <vector>

#include "engine/problem.h"
#include "engine/quadratic_cost.h"
#include "model/actuator_set.h"
#include "model/plant_types.h"

namespace has {

using QuadraticCost = engine::QuadraticCost<kStateDim, kControlDim>;

struct OptimalControlProblem {
  State x0 = State::Zero();
  int horizon = 150;
  QuadraticCost cost;
  ControlBounds bounds;
  ActuatorSet actuators = ActuatorSet::kHybrid;

  // The box the solver works in: masked controls get the box [0, 0].
  ControlBounds effective_bounds() const;

  // The problem as the engine solves it; it refers to this->cost, so this problem
  // must outlive the solve.
  engine::Problem<kStateDim, kControlDim> engine_problem() const;

  // A tracking problem: a running state weight (the reference is then cost.x_ref, or
  // x_des at every knot).
  bool tracks() const { return cost.tracks() || !cost.x_ref.empty(); }
};

// How far a trajectory (N + 1 states) is from the problem's reference: the RMS over
// the knots k = 0..N of the state component `index` minus the reference's.
double tracking_rms(const OptimalControlProblem& problem, const std::vector<State>& states, int index);

// The running state cost of a trajectory: dt sum_{k<N} (x_k - r_k)' Wx_run (x_k - r_k).
double tracking_cost(const OptimalControlProblem& problem, const std::vector<State>& states);

}  // namespace has
