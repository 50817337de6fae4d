// The paper's figures from our runs: Fig. 3 (phase planes of the three actuator sets,
// per case, the target marked) and Fig. 4 (time courses of the hybrid, the spans
// where the pneumatic is active shaded).
#pragma once

#include <string>
#include <vector>

#include "app/planning.h"

namespace has {

struct ReproducedRun {
  int which;                 // the paper's case, 1 or 2
  ActuatorSet set;
  PlanOutcome plan;          // the default plan (with the escape from poor optima)
  PlanOutcome single_start;  // one ILQG solve from zero controls, for comparison
};

// A valve counts as active while its voltage exceeds this (V).
inline constexpr double kPneumaticActiveVoltage = 0.01;

void draw_phase_planes(const std::vector<ReproducedRun>& runs, const std::string& path);
void draw_time_courses(const std::vector<ReproducedRun>& runs, const std::string& path);

}  // namespace has
