// A studio session file keeps the whole session, not only the task: the scenario keys
// (the settings, exactly as a scenario file holds them) beside the planner options, the
// run's speed, loop and pause, the view toggles, the three-set overlay and the camera,
// under a version number:
//
//   {"studio_session": 1,
//    "scenario": { ...every scenario key... },
//    "planner": {"escape": true, "max_iterations": 300, "auto_replan": true, "plan_with_plant": false},
//    "run": {"speed": 0.5, "loop": true, "paused": false},
//    "view": {"ghosts": true, "trace": true, "overlay": true, "plots": true, "panel": true,
//             "overlay_sets": false},
//    "camera": {"camera": -1, "azimuth": 90, "elevation": -5, "distance": 4, "lookat": [0, 0, 0.05]}}
//
// Reading is strict, as the scenario's: an unknown key, a wrong type, another version or
// a bad scenario is refused with the field named, and nothing of the session changes.
#pragma once

#include <string>

#include <mujoco/mujoco.h>

#include "app/studio/plan_request.h"
#include "app/studio/studio_view.h"
#include "scenario/scenario.h"

namespace has::studio {

inline constexpr int kSessionFileVersion = 1;

struct SessionFile {
  Scenario scenario;
  PlannerOptions planner;
  double speed = 1.0;
  bool loop = true, paused = false;
  ViewOptions view;
  bool show_plots = true, show_panel = true, overlay_sets = false;
  CameraPose camera;
};

std::string session_file_json(const SessionFile& s);
// Throws ScenarioError ("SOURCE: field \"planner.max_iterations\": ...").
SessionFile parse_session_file(const std::string& text, const std::string& source);

}  // namespace has::studio
