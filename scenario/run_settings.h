// What `record` and `screenshot` (and the studio) do with a plan besides planning it:
// how the MuJoCo plant is run, for how long, disturbed how, mismatched how, and how
// the pictures are taken. Part of the scenario file (scenario/scenario_json.h).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "model/plant_parameters.h"
#include "sim/closed_loop.h"
#include "sim/disturbance.h"
#include "sim/run_mode.h"

namespace has {

struct RunSettings {
  RunMode mode = RunMode::kFeedback;  // "run_mode"
  double duration_s = 2.0;            // simulated time, may exceed the plan's horizon
  int replan_every = 1;               // MPC: re-plan every this many control steps
  Disturbance disturbance;            // "disturbance": {kind, time_s, torque, duration_s}
  // "plant": {"alpha": 80, ...}: the simulated plant's parameters that differ from the
  // MJCF (model mismatch); the planner keeps the MJCF's. Names: parameter_names().
  std::vector<std::pair<std::string, double>> plant;
  int width = 640, height = 480;      // video and screenshot size, even, <= 1920 x 1080
  double fps = 30.0;                  // video frame rate
  double time_s = 0.0;                // "time_s": when the screenshot is taken
};

// The simulated plant: `base` with the overrides applied (ModelError-free: names and
// values were checked when the scenario was read).
PlantParameters simulated_plant(const PlantParameters& base, const RunSettings& run);

// The batch simulation the run settings ask for (record, screenshot), lasting
// `duration_s`, with the simulated plant `simulated_plant(base, run)`.
ClosedLoopSettings closed_loop_settings(const RunSettings& run, const PlantParameters& base,
                                        double duration_s);

// Empty, or the first problem as `field "...": ...`.
std::string check_run_settings(const RunSettings& run);

bool same_run_settings(const RunSettings& a, const RunSettings& b);

}  // namespace has
