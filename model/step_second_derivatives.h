// Exact second derivatives of one discrete step (model/reference_dynamics.h), for
// solvers that need the Hessian of a Lagrangian (certify/'s direct transcription).
//
// The step is linear in u (eqs. 1 and 4) and, in x, nonlinear only through the joint
// acceleration: the muscle forces of eq. (2) in (theta, P1, P2), gravity m g s
// sin(theta) of eq. (6); the motor torque of eq. (5) is piecewise linear in i (its
// saturation at tau_m_max has no curvature off the kink), and so is the hard string
// flag. Hence the Hessian of lambda' F(x, u) is c(lambda) * d2(accel)/dx2 with
//   explicit Euler (eq. 11): c = dt lambda_omega,             inertia I;
//   MuJoCo Euler:            c = dt lambda_omega + dt^2 lambda_theta (theta+ uses
//                            omega+),                        inertia I + dt mu.
#pragma once

#include <Eigen/Core>

#include "model/plant_parameters.h"
#include "model/plant_types.h"
#include "model/reference_dynamics.h"

namespace has {

inline constexpr int kStepVariables = kStateDim + kControlDim;  // (x, u)
using StepHessian = Eigen::Matrix<double, kStepVariables, kStepVariables>;

// d2/dx2 of the joint torque tau_a + tau_m (eqs. 2, 3, 5): non-zero only in the
// (theta, P1, P2) block.
StateMatrix joint_torque_hessian(const PlantParameters& p, const State& x);

// The symmetric 8x8 Hessian of lambda' discrete_step(p, scheme, dt, x, u) in (x, u),
// x first. The u rows and columns are zero (the step is linear in u).
StepHessian step_hessian(const PlantParameters& p, DiscreteScheme scheme, double dt,
                         const State& x, const Control& u, const State& lambda);

}  // namespace has
