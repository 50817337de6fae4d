// The sweep manifest: a base scenario and the axes to vary. A JSON object:
//   "base":  path of a scenario file (relative to the manifest), or a scenario object;
//   "axes":  {NAME: AXIS, ...}, crossed with each other (a full grid), where AXIS is
//              {"values": [v, ...]}                       a list (numbers or strings)
//              {"linear": {"from": a, "to": b, "count": n}}   n evenly spaced values
//              {"log":    {"from": a, "to": b, "count": n}}   n log-spaced values, a, b > 0
//   "latin_hypercube": {"samples": n, "seed": s, "axes": {NAME: {"from": a, "to": b,
//              "log": false}, ...}}   n seeded Latin-hypercube points, crossed with "axes";
//   "plan":  {"single_start": false, "budget_s": 120}   the options of every plan job.
// An axis NAME is a scenario key ("dt", "horizon_s", "actuators", "run_mode", ...), an
// element of a scenario vector ("Wu[2]", "x0[0]"), a disturbance field
// ("disturbance.torque"), a simulated-plant mismatch ("plant.alpha": the plant differs
// from the planner's model), or a Table I parameter ("alpha", "ki": the model itself,
// written per case as an MJCF). Unknown keys are errors, like in a scenario file.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace has::sweep {

// Every refusal of a manifest; the message names the manifest and the key or axis.
class ManifestError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One value of an axis: a number or, for enum keys ("actuators"), a string.
struct AxisValue {
  bool is_text = false;
  double number = 0.0;
  std::string text;
};
std::string to_string(const AxisValue& v);  // the shortest exact decimal, or the text

struct GridAxis {
  std::string name;
  std::vector<AxisValue> values;  // not empty
};

struct SampledAxis {  // one dimension of the Latin hypercube
  std::string name;
  double from = 0.0, to = 0.0;
  bool log = false;
};

struct LatinHypercube {
  int samples = 0;  // 0 = none
  std::uint64_t seed = 0;
  std::vector<SampledAxis> axes;
};

struct PlanOptions {
  bool single_start = false;
  double budget_s = 120.0;
};

struct Manifest {
  std::string source;       // the manifest's file name, for messages
  std::string base_json;    // the base scenario's text, as read
  std::string base_source;  // its file, or "MANIFEST (base)" for an inline object
  std::vector<GridAxis> grid;
  LatinHypercube hypercube;
  PlanOptions plan;
};

// n evenly spaced values from `from` to `to` (both included; n = 1: `from`).
std::vector<double> linear_range(double from, double to, int count);
// n values evenly spaced in log: from * (to / from)^(k / (n - 1)).
std::vector<double> log_range(double from, double to, int count);

// `samples` points in [0, 1)^dims, one per stratum of each dimension (a Latin
// hypercube): dimension d of point k is (perm_d[k] + u) / samples with a seeded
// permutation and jitter (std::mt19937_64, so the same seed gives the same points).
std::vector<std::vector<double>> latin_hypercube_unit(int samples, int dims, std::uint64_t seed);

// Parses and checks the manifest's structure (keys, types, non-empty ranges). Axis
// names and values are checked against the scenario by expand_manifest.
// A relative "base" path is read from `folder`.
Manifest parse_manifest(const std::string& json_text, const std::string& source_name,
                        const std::string& folder);
Manifest load_manifest(const std::string& path);

}  // namespace has::sweep
