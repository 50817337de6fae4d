// Expanding a manifest into its cases, every one checked before any job starts: the
// grid axes crossed with each other and with the Latin-hypercube samples, each case's
// scenario read back through the scenario parser and checked against its model.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "model/plant_parameters.h"
#include "sweep/manifest.h"

namespace has::sweep {

// Where an axis acts.
enum class AxisTarget {
  kScenario,  // a key of the scenario file (incl. "Wu[2]", "disturbance.torque", "plant.alpha")
  kModel,     // a Table I parameter of the model: planner and plant (an MJCF per case)
};
AxisTarget axis_target(const std::string& name);

// Whether an axis changes how the plan is run on the plant, not the plan itself
// (run_mode, duration_s, replan_every, disturbance.*, plant.*): such a sweep's jobs are
// `record` runs, whose executed trajectory merge reads.
bool is_run_axis(const std::string& name);

struct SweepCase {
  std::string name;                       // "c0000", ... (zero-padded to the count)
  std::vector<AxisValue> values;          // one per axis, in axis_names() order; Table I
                                          // values rounded to the 6 digits an MJCF holds
  std::string scenario_json;              // the case's scenario file, model path left to write
  std::vector<std::pair<std::string, double>> model_overrides;  // Table I values of its MJCF
};

struct Expansion {
  std::vector<std::string> axis_names;  // grid axes, then the hypercube's
  std::vector<SweepCase> cases;
  bool run_jobs = false;                // any is_run_axis: the jobs are `record`
  std::string base_model;               // the base scenario's MJCF (absolute; "" = shipped)
};

// Every case of the manifest, in grid order (the last axis fastest) then sample
// order. Throws ManifestError naming the axis (and value) for an unknown axis, a
// value the scenario or the model refuses, or a combination that is refused (naming
// the case and its values). Loads the base model once; no file is written.
Expansion expand_manifest(const Manifest& manifest);

}  // namespace has::sweep
