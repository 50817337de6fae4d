// The analytic reference model of the hybrid ankle in Eigen: the continuous dynamics
// x' = f(x, u) of paper eq. (8) (assembled from eqs. 1 to 7), two discretisations of
// it, and their exact Jacobians.
//
//  - DiscreteScheme::kExplicitEuler: the paper's eq. (11), x+ = x + dt f(x, u).
//  - DiscreteScheme::kMujocoEuler: what MuJoCo 2.2.2's Euler integrator does to this
//    MJCF: activations (P1, P2, i) by explicit Euler; the joint velocity with the
//    viscous damping taken implicitly, omega+ = omega + dt (tau - mu omega - m g s
//    sin theta) / (I + dt mu); then the angle with the new velocity, theta+ = theta +
//    dt omega+. With this scheme the reference matches mj_step step for step.
//
// Controls are used as given: callers keep them inside ControlBounds (the ILQG box-QP
// does; the MuJoCo callbacks clamp exactly like MuJoCo does for limited controls).
#pragma once

#include <string_view>
#include <optional>

#include "model/plant_parameters.h"
#include "model/plant_types.h"

namespace has {

enum class DiscreteScheme { kExplicitEuler, kMujocoEuler };

std::string_view to_string(DiscreteScheme scheme);  // "euler" or "mujoco"
std::optional<DiscreteScheme> scheme_from_string(std::string_view name);

// The torques and flags at a state (eqs. 2, 3, 5), for plots and the trajectory file.
struct JointTorques {
  double tau_a;  // antagonistic pneumatic torque r (F1 - F2)
  double tau_m;  // motor torque ki i (limited by tau_m_max)
  double h1, h2; // the string flags
};
JointTorques joint_torques(const PlantParameters& p, const State& x);

// Continuous dynamics f(x, u); fills the Jacobians when the pointers are non-null.
State continuous_dynamics(const PlantParameters& p, const State& x, const Control& u,
                          StateMatrix* fx = nullptr, ControlMatrix* fu = nullptr);

// One discrete step of length dt; fills d(x+)/dx and d(x+)/du when non-null.
State discrete_step(const PlantParameters& p, DiscreteScheme scheme, double dt,
                    const State& x, const Control& u, StateMatrix* A = nullptr,
                    ControlMatrix* B = nullptr);

}  // namespace has
