// A plant on which a wrong equation cannot hide: every parameter distinct from the
// others, non-zero and not 1 (Table I has Lp = Rp = 1, gamma = 0 and no motor limit,
// so a swap of Lp and Rp, a bias that reads the wrong string, or a wrong derivative
// under saturation gave the same numbers), and probe states on which every branch is
// active: both strings taut, each string slack, the motor saturated either way and
// unsaturated. dt = 0.01 stays below 2 Lm/Rm = 0.022 s (a stable Euler step).
#pragma once

#include <vector>

#include "model/plant_parameters.h"
#include "model/plant_types.h"

namespace has::test {

inline PlantParameters distinct_parameters() {
  PlantParameters p;
  p.Lp = 0.83;
  p.Rp = 1.27;
  p.alpha = 93.0;
  p.beta = 1.6;
  p.gamma = 2.3;   // the bias force of a taut string (eq. 2)
  p.keps = 0.47;
  p.r = 0.52;
  p.L0 = 0.61;
  p.slack_width = 0.037;
  p.Lm = 0.013;
  p.Rm = 1.18;
  p.vc = 0.021;
  p.ki = 1.93;
  p.tau_m_max = 1.4;  // reached at |i| = 0.725
  p.I = 1.07;
  p.mu = 0.0031;
  p.m = 1.13;
  p.s = 0.27;
  p.g = 9.79;
  return p;
}

// Margins of eq. (2) with the parameters above (L0 keps = 0.2867, r = 0.52): string 1
// is taut while 0.2867 P1 >= 0.52 theta, string 2 while 0.2867 P2 >= -0.52 theta. Every
// margin is at least 0.014 from zero and |ki i| at least 0.24 from tau_m_max, far beyond
// the finite-difference steps of the tests.
inline std::vector<State> branch_states() {
  return {State(0.05, 0.3, 0.6, 0.5, 0.2),      // both taut, motor unsaturated
          State(0.4, -1.0, 0.1, 0.7, 0.9),      // string 1 slack, motor saturated +
          State(-0.5, 1.5, 0.8, 0.05, -0.85),   // string 2 slack, motor saturated -
          State(-1.0, 1.7, 0.2, 0.3, 0.0)};     // string 2 slack, no current
}

}  // namespace has::test
