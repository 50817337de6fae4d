// Seeded random scenarios covering what the studio's panel can set, for the
// optimality benchmark (docs/optimality.md): scenario `index` of suite `seed` is the
// same on every machine (SplitMix64, no <random> distributions, whose output the C++
// standard leaves to the library).
//
// Each field is drawn independently:
//  - actuators: motor, pneumatic or hybrid, equally likely;
//  - slack: hard (60 %) or smooth at the model's width (40 %);
//  - dt: 0.01 s (80 %) or 0.005 s (20 %); horizon_s uniform in [0.5, 3] s, on the dt grid;
//  - x0: theta in [-1.2, 1.2] rad, omega in [-2, 2] rad/s, each pressure 0 (50 %) or
//    in [0, 1], the current 0 (50 %) or in [-1, 1];
//  - x_des: theta 0 (30 %) or in [-0.8, 0.8], omega 0 (80 %) or in [-1, 1], pressures
//    and current in their ranges (weighted only when their Wx entry is drawn non-zero);
//  - Wx: theta 10^[0, 4], omega 10^[-1, 3], each of P1, P2, i 0 (70 %) or 10^[-2, 2];
//  - Wu: each control 10^[-5, -1] (four decades, the paper's 1e-4 and 0.1 inside);
//  - backend: analytic (90 %, the paper's explicit Euler; 1 in 5 of those with MuJoCo's
//    scheme) or mujoco (10 %).
#pragma once

#include <cstdint>

#include "scenario/scenario.h"

namespace has {

Scenario random_scenario(std::uint64_t seed, int index);

}  // namespace has
