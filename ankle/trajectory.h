// The engine's trajectory and policy at the ankle's dimensions, and the paper's
// Table III totals of a control sequence.
#pragma once

#include <vector>

#include "engine/trajectory.h"
#include "model/plant_types.h"

namespace has {

using Trajectory = engine::Trajectory<kStateDim, kControlDim>;
using FeedbackGain = engine::Dims<kStateDim, kControlDim>::FeedbackGain;

// The paper's Table III totals: Um = sum_k vm_k^2, Ua = sum_k (vv1_k^2 + vv2_k^2).
struct ControlTotals {
  double Um = 0.0;
  double Ua = 0.0;
};
ControlTotals control_totals(const std::vector<Control>& controls);

// The policy's control at step k for the actual state x, inside the box.
Control policy_control(const Trajectory& plan, int k, const State& x, const ControlBounds& box);

}  // namespace has
