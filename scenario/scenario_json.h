// The scenario file: a JSON object with the keys
//   name, model (strings), x0, x_des, Wx (arrays of 5 numbers), Wu (3 numbers, in the
//   order vv1, vv2, vm), horizon_s, dt (numbers), actuators ("hybrid" | "motor" |
//   "pneumatic"), slack ("hard" | "smooth"), backend ("analytic" | "mujoco"),
//   scheme ("euler" | "mujoco"); and for running the plan (scenario/run_settings.h):
//   run_mode ("open_loop" | "feedback" | "mpc"), duration_s, replan_every, disturbance
//   ({kind: "none" | "impulse" | "step", time_s, torque, duration_s}), plant ({name:
//   value} overrides of the simulated plant), width, height, fps, time_s.
// Every key is optional and defaults to the Scenario default, except that "scheme"
// defaults to "mujoco" when backend is "mujoco". Unknown and repeated keys are errors,
// so a misspelt key is never silently ignored.
#pragma once

#include <stdexcept>
#include <string>

#include "scenario/scenario.h"

namespace has {

// Every failure to read or write a scenario file. The message starts with the file
// (or source) name and names the offending field, e.g.
//   case.json: field "Wx": expected an array of 5 numbers, got 4
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A scenario file is a few hundred bytes; anything beyond this is refused unread.
inline constexpr std::size_t kMaxScenarioFileBytes = 1 << 20;

// Parses and validates (check_scenario) a scenario; `source_name` prefixes messages.
Scenario parse_scenario(const std::string& json_text, const std::string& source_name);

// Reads and parses the file at `path`.
Scenario load_scenario(const std::string& path);

// Pretty JSON (2-space indent) with every key, defaults included, in the order above.
// Numbers are written in their shortest form that reads back as the same double, so
// parse_scenario(scenario_to_json(s)) is same_scenario with s for any valid s.
std::string scenario_to_json(const Scenario& s);

// Writes the file atomically (a temporary file in the same folder, then rename), so a
// reader sees the old file or the new one, never a partial one. Refuses a scenario
// that check_scenario rejects, since it could not be loaded again.
void save_scenario(const Scenario& s, const std::string& path);

}  // namespace has
