// A planned trajectory and the affine policy around it (paper eqs. 16 to 18):
//   u_k = clamp(controls[k] + gains[k] (x - states[k]))
#pragma once

#include <vector>

#include "engine/plant.h"

namespace has::engine {

template <int NX, int NU>
struct Trajectory {
  using State = typename Dims<NX, NU>::State;
  using Control = typename Dims<NX, NU>::Control;
  using FeedbackGain = typename Dims<NX, NU>::FeedbackGain;

  std::vector<State> states;         // N + 1 states, states[0] = x0
  std::vector<Control> controls;     // N controls
  std::vector<FeedbackGain> gains;   // N feedback gains L_k (zero rows for clamped controls)

  int horizon() const { return static_cast<int>(controls.size()); }
};

// The policy's control at step k for the actual state x, inside [lower, upper].
template <int NX, int NU>
typename Dims<NX, NU>::Control policy_control(const Trajectory<NX, NU>& plan, int k,
                                              const typename Dims<NX, NU>::State& x,
                                              const typename Dims<NX, NU>::Control& lower,
                                              const typename Dims<NX, NU>::Control& upper) {
  const typename Dims<NX, NU>::Control u = plan.controls[k] + plan.gains[k] * (x - plan.states[k]);
  return u.cwiseMax(lower).cwiseMin(upper);
}

}  // namespace has::engine
