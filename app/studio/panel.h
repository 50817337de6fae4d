// The studio's control panel (Dear ImGui), one fixed window on the left: the planner's
// status and options, the run (mode, pause, reset, step, speed), the task (actuator set,
// point-to-point or tracking with the reference's kind, parameters and Wx_run, start
// with the paper's presets, target, horizon, dt, slack law, back-end), the cost
// weights (logarithmic sliders: they span decades), the Table I parameters of the
// simulated plant, the disturbance, files (settings, MJCF, screenshot, video) and the
// view. Every edit goes through StudioSession::apply, so the panel can never leave the
// settings in a state a scenario file could not hold; a refusal shows as the error.
//
// Nothing in the panel appears or disappears with the state of the session: messages,
// errors and the recording are in the status bar (status_bar.h), and every status line
// of a section is always drawn (dimmed when it has nothing to say), so a click lands on
// the control that was under the pointer when the user aimed.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/studio/session.h"
#include "app/studio/studio_layout.h"
#include "app/studio/studio_view.h"

namespace has::studio {

struct RecentFile {
  std::string path;  // absolute
  bool session = false;  // a session file (else a settings file)
};

// What the panel shows and edits besides the session.
struct PanelState {
  std::string settings_path = "studio_settings.json";
  std::string model_path;
  std::string screenshot_path = "studio.png";  // a base: pictures are studio-0001.png, ...
  std::string video_path = "studio.mp4";       // likewise studio-0001.mp4, ...
  std::string csv_path = "studio.csv";         // the trial as CSV: studio-0001.csv, ...
  std::string session_path = "studio_session.json";
  std::vector<RecentFile> recent;              // settings and session files, newest first
  bool recording = false;
  std::string recording_text;  // e.g. "recording /abs/studio-0001.mp4: 42 frames"
  double fps = 0.0;            // of the render loop, measured by the driver
  bool offscreen = false;      // headless: frames are drawn on demand, a rate means nothing
  // Panel sections to open (true) or close at the next frame, by name: plan, run, task,
  // cost, plant, disturbance, files, view (the script's `show NAME on|off`).
  std::map<std::string, bool> open_sections;
  std::string selected;        // the body selected in the view
  std::string camera_name;     // "free" or the MJCF camera shown
  ViewOptions view;
  bool show_panel = true;      // Tab
  bool show_plots = true;      // Shift+Tab
  bool show_help = false;      // F1
  bool reset_camera = false;   // set by the panel, handled by the driver
  // Where the named controls were drawn in the last frame (logical pixels): the
  // script's `click NAME` and the layout tests read it.
  std::map<std::string, LayoutRect> layout;
};

// What the panel asks of the driver (it owns the pixels).
struct PanelRequests {
  std::optional<std::string> save_session, load_session;
  std::optional<std::string> screenshot;
  std::optional<std::string> record_start;
  bool record_stop = false;
};

// Puts `path` first in the recent files (absolute, at most 8, no repeats).
void remember_file(PanelState& state, const std::string& path, bool session);

class StudioPanel {
 public:
  PanelRequests draw(StudioSession& session, PanelState& state, ImVec2 pos, ImVec2 size);

 private:
  void plan_section(StudioSession& session, PanelState& state);
  void run_section(StudioSession& session, PanelState& state);
  void task_section(StudioSession& session, PanelState& state, Scenario& next);
  // The task's kind: point-to-point (eq. 19 as printed) or tracking a reference (its
  // kind, parameters and the running weight Wx_run), every field always drawn and
  // greyed out where it does not apply, so that nothing moves with the choice.
  void tracking_rows(StudioSession& session, PanelState& state, Scenario& next);
  void task_kind_row(PanelState& state, Scenario& next, bool tracking);
  void reference_kind_row(StudioSession& session, PanelState& state, Scenario& next);
  void reference_parameter_rows(StudioSession& session, PanelState& state, Scenario& next);
  void reference_csv_field(StudioSession& session, PanelState& state, Scenario& next);
  void running_weight_row(StudioSession& session, PanelState& state, Scenario& next);
  void cost_section(PanelState& state, Scenario& next);
  void plant_section(StudioSession& session, PanelState& state, Scenario& next);
  void disturbance_section(StudioSession& session, PanelState& state, Scenario& next);
  void files_section(StudioSession& session, PanelState& state, PanelRequests& requests);
  void view_section(PanelState& state);
  bool header(PanelState& state, const char* name, const char* label, bool default_open);
  // A number typed in a field, applied when the field loses focus or on Enter (not at
  // every keystroke, and never lost); false while the user is still typing.
  bool number_field(StudioSession& session, PanelState& state, const std::string& label,
                    double* value, const char* format);

  int base_generation_ = -1;
  PlantParameters base_;  // the MJCF's own parameters (what an override departs from)
  std::map<std::string, std::string> drafts_;  // the text of the number field being edited
  // The tracking task last left for point-to-point, restored when tracking is chosen
  // again (a first choice gets a sine and the gait task's weights).
  Reference tracking_reference_;
  State tracking_weight_ = State::Zero();
  // Each kind's parameters as last set, so that switching kinds loses none of them
  // while the settings hold only the chosen kind's (as a scenario file does).
  std::array<Reference, 4> reference_by_kind_;
  bool references_seeded_ = false;
  std::string csv_draft_;  // the reference CSV's path as typed
};

}  // namespace has::studio
