#include "engine/trajectory.h"

namespace has {

Control policy_control(const Trajectory& plan, int k, const State& x, const ControlBounds& box) {
  const Control u = plan.controls[k] + plan.gains[k] * (x - plan.states[k]);
  return u.cwiseMax(box.lower).cwiseMin(box.upper);
}

}  // namespace has
