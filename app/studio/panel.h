// The studio's control panel (Dear ImGui), one fixed window on the left: the planner's
// status and options, the run (mode, pause, reset, step, speed), the task (actuator set,
// start with the paper's presets, target, horizon, dt, slack law, back-end), the cost
// weights (logarithmic sliders: they span decades), the Table I parameters of the
// simulated plant, the disturbance, files (settings, MJCF, screenshot, video) and the
// view. Every edit goes through StudioSession::apply, so the panel can never leave the
// settings in a state a scenario file could not hold; a refusal shows as the error.
#pragma once

#include <map>
#include <optional>
#include <string>

#include <imgui.h>

#include "app/studio/session.h"
#include "app/studio/studio_view.h"

namespace has::studio {

// What the panel shows and edits besides the session.
struct PanelState {
  std::string settings_path = "studio_settings.json";
  std::string model_path;
  std::string screenshot_path = "studio.png";
  std::string video_path = "studio.mp4";
  bool recording = false;
  std::string recording_text;  // e.g. "recording studio.mp4: 42 frames"
  double fps = 0.0;            // of the render loop, measured by the driver
  bool offscreen = false;      // headless: frames are drawn on demand, a rate means nothing
  // Panel sections to open (true) or close at the next frame, by name: plan, run, task,
  // cost, plant, disturbance, files, view (the script's `show NAME on|off`).
  std::map<std::string, bool> open_sections;
  std::string selected;        // the body selected in the view
  ViewOptions view;
  bool show_plots = true;
  bool reset_camera = false;   // set by the panel, handled by the driver
};

// What the panel asks of the driver (it owns the pixels).
struct PanelRequests {
  std::optional<std::string> screenshot;
  std::optional<std::string> record_start;
  bool record_stop = false;
};

class StudioPanel {
 public:
  PanelRequests draw(StudioSession& session, PanelState& state, ImVec2 pos, ImVec2 size);

 private:
  void status(StudioSession& session, PanelState& state);
  void plan_section(StudioSession& session, PanelState& state);
  void run_section(StudioSession& session, PanelState& state);
  void task_section(PanelState& state, Scenario& next);
  void cost_section(PanelState& state, Scenario& next);
  void plant_section(StudioSession& session, PanelState& state, Scenario& next);
  void disturbance_section(PanelState& state, Scenario& next);
  void files_section(StudioSession& session, PanelState& state, PanelRequests& requests);
  void view_section(PanelState& state);
  bool header(PanelState& state, const char* name, const char* label, bool default_open);

  int base_generation_ = -1;
  PlantParameters base_;  // the MJCF's own parameters (what an override departs from)
};

}  // namespace has::studio
