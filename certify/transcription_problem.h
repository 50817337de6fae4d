// The discrete optimal control problem the certificate solves, stated on its own so
// that certify/ shares nothing with engine/ but the plant (model/):
//   minimise  V = (x_des - x_N)' Wx (x_des - x_N) + dt sum_k u_k' Wu u_k   (eq. 19, 14)
//   subject to x_{k+1} = discrete_step(plant, scheme, dt, x_k, u_k),  x_0 given,
//              bounds.lower <= u_k <= bounds.upper, masked controls = 0.
// `plant` carries the requested slack law and width.
#pragma once

#include <string>
#include <vector>

#include "model/actuator_set.h"
#include "model/plant_parameters.h"
#include "model/plant_types.h"
#include "model/reference_dynamics.h"

namespace has {

struct TranscriptionProblem {
  State x0 = State::Zero();
  State x_des = State::Zero();
  State Wx = State::Zero();      // diagonal terminal weight
  Control Wu = Control::Zero();  // diagonal control weight (vv1, vv2, vm)
  double dt = 0.01;
  int horizon = 150;             // N control steps
  ControlBounds bounds;          // the MJCF ctrlrange
  ActuatorSet actuators = ActuatorSet::kHybrid;
  PlantParameters plant;
  DiscreteScheme scheme = DiscreteScheme::kExplicitEuler;

  // The box with masked controls pinned to [0, 0].
  ControlBounds effective_bounds() const;
};

// Empty when the problem can be solved; otherwise a message naming the field.
std::string check_transcription_problem(const TranscriptionProblem& problem);

// x_0 = problem.x0, then x_{k+1} = discrete_step under `plant` (N + 1 states).
std::vector<State> roll_out(const TranscriptionProblem& problem, const PlantParameters& plant,
                            const std::vector<Control>& controls);

// V of the states and controls as given (no rollout).
double transcription_cost(const TranscriptionProblem& problem, const std::vector<State>& states,
                          const std::vector<Control>& controls);

}  // namespace has
