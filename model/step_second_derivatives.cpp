#include "model/step_second_derivatives.h"

#include <cmath>

#include "model/muscle.h"

namespace has {

StateMatrix joint_torque_hessian(const PlantParameters& p, const State& x) {
  // tau_a = r (F1(P1, r theta) - F2(P2, -r theta)), eq. (3).
  const MuscleForceCurvature c1 = muscle_force_curvature(p, 0, x[kP1], p.r * x[kTheta]);
  const MuscleForceCurvature c2 = muscle_force_curvature(p, 1, x[kP2], -p.r * x[kTheta]);
  const double r = p.r, r2 = p.r * p.r;
  StateMatrix H = StateMatrix::Zero();
  H(kTheta, kTheta) = r2 * r * (c1.d2force_dlength2 - c2.d2force_dlength2);
  H(kTheta, kP1) = H(kP1, kTheta) = r2 * c1.d2force_dP_dlength;
  H(kTheta, kP2) = H(kP2, kTheta) = r2 * c2.d2force_dP_dlength;
  H(kP1, kP1) = r * c1.d2force_dP2;
  H(kP2, kP2) = -r * c2.d2force_dP2;
  return H;
}

StepHessian step_hessian(const PlantParameters& p, DiscreteScheme scheme, double dt,
                         const State& x, const Control& /*u*/, const State& lambda) {
  const bool mujoco = scheme == DiscreteScheme::kMujocoEuler;
  const double inertia = mujoco ? p.I + dt * p.mu : p.I;
  const double weight =
      dt * lambda[kOmega] + (mujoco ? dt * dt * lambda[kTheta] : 0.0);
  // accel = (tau - mu omega - m g s sin(theta)) / inertia, eq. (6).
  StateMatrix accel_hessian = joint_torque_hessian(p, x);
  accel_hessian(kTheta, kTheta) += p.m * p.g * p.s * std::sin(x[kTheta]);
  StepHessian H = StepHessian::Zero();
  H.topLeftCorner<kStateDim, kStateDim>() = (weight / inertia) * accel_hessian;
  return H;
}

}  // namespace has
