// A planned trajectory and the affine policy around it (paper eqs. 16 to 18):
//   u_k = clamp(controls[k] + gains[k] (x - states[k]))
#pragma once

#include <vector>

#include "model/plant_types.h"

namespace has {

using FeedbackGain = Eigen::Matrix<double, kControlDim, kStateDim>;

struct Trajectory {
  std::vector<State> states;         // N + 1 states, states[0] = x0
  std::vector<Control> controls;     // N controls
  std::vector<FeedbackGain> gains;   // N feedback gains L_k (zero rows for clamped controls)

  int horizon() const { return static_cast<int>(controls.size()); }
};

// The paper's Table III totals: Um = sum_k vm_k^2, Ua = sum_k (vv1_k^2 + vv2_k^2).
struct ControlTotals {
  double Um = 0.0;
  double Ua = 0.0;
};
ControlTotals control_totals(const std::vector<Control>& controls);

// The policy's control at step k for the actual state x, inside the box.
Control policy_control(const Trajectory& plan, int k, const State& x, const ControlBounds& box);

}  // namespace has
