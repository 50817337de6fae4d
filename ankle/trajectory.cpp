#include "ankle/trajectory.h"

namespace has {

Control policy_control(const Trajectory& plan, int k, const State& x, const ControlBounds& box) {
  return engine::policy_control(plan, k, x, box.lower, box.upper);
}

ControlTotals control_totals(const std::vector<Control>& controls) {
  ControlTotals totals;
  for (const Control& u : controls) {
    totals.Um += u[kMotor] * u[kMotor];
    totals.Ua += u[kValve1] * u[kValve1] + u[kValve2] * u[kValve2];
  }
  return totals;
}

}  // namespace has
