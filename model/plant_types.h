// The state and control vectors of the hybrid ankle (paper eq. 8) and their layout.
#pragma once

#include <Eigen/Core>

namespace has {

inline constexpr int kStateDim = 5;    // x = [theta, omega, P1, P2, i]
inline constexpr int kControlDim = 3;  // u = [vv1, vv2, vm]

using State = Eigen::Matrix<double, kStateDim, 1>;
using Control = Eigen::Matrix<double, kControlDim, 1>;
using StateMatrix = Eigen::Matrix<double, kStateDim, kStateDim>;      // d(x')/dx
using ControlMatrix = Eigen::Matrix<double, kStateDim, kControlDim>;  // d(x')/du

// Indices into State.
enum StateIndex : int { kTheta = 0, kOmega = 1, kP1 = 2, kP2 = 3, kCurrent = 4 };
// Indices into Control; also the MJCF actuator order (valve 1, valve 2, motor).
enum ControlIndex : int { kValve1 = 0, kValve2 = 1, kMotor = 2 };

// The control box of the paper (Sec. IV-B): 0 <= vv1, vv2 <= 1, -1 <= vm <= 1.
struct ControlBounds {
  Control lower = Control(0.0, 0.0, -1.0);
  Control upper = Control(1.0, 1.0, 1.0);
};

}  // namespace has
