// The trajectory CSV shared by `plan` (the planned trajectory) and `record` (the
// executed one): t,theta,omega,P1,P2,i,vv1,vv2,vm,tau_a,tau_m,h1,h2 and, for executed
// runs, a last column with the disturbance torque. A row without a control (the final
// state) leaves the control columns empty. Numbers read back as the same doubles.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/plant_types.h"
#include "model/reference_dynamics.h"

namespace has {

struct TrajectoryRow {
  double t = 0.0;
  State x;
  std::optional<Control> u;          // empty for the final state
  JointTorques torques;              // at x
  std::optional<double> disturbance; // written only when the table has that column
};

std::string trajectory_csv(const std::vector<TrajectoryRow>& rows, bool disturbance_column);

}  // namespace has
