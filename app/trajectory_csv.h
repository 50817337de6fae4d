// The trajectory CSV shared by `plan` (the planned trajectory) and `record` (the
// executed one): t,theta,omega,P1,P2,i,vv1,vv2,vm,tau_a,tau_m,h1,h2 and, for executed
// runs, a last column with the disturbance torque; a tracking plan adds theta_ref and
// omega_ref, its reference at each row's knot, so that the plan folder alone says what
// the plan followed (`hybrid-studio figure` draws from it). A row without a control
// (the final state) leaves the control columns empty. Numbers read back as the same
// doubles.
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

// The reference at each row, as long as the rows.
struct ReferenceColumns {
  std::vector<double> theta, omega;
};

// Throws std::invalid_argument when `reference` is given and not as long as `rows`.
std::string trajectory_csv(const std::vector<TrajectoryRow>& rows, bool disturbance_column,
                           const ReferenceColumns* reference = nullptr);

}  // namespace has
