// The studio's 3D view: the ankle as AnkleScene draws it (state-coloured muscles,
// strings and motor, ghosts of the plan at future angles, the target marker), seen
// through a free camera that the mouse moves as in MuJoCo's own viewer, plus
//  - the trace of the foot tip: where the plan takes it (blue) beside where the
//    simulated plant has taken it this trial (orange);
//  - a selected body (double-click) and the spring of a Ctrl-drag perturbation;
//  - the MuJoCo overlays of render/overlay.h (caption, torque bars, live torque figure).
//
// The view keeps its own copy of the session's plant model, rebuilt (with its GPU
// resources) when another MJCF is loaded and refreshed when the plant's parameters
// change. It needs the GL context current in every call.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include <mujoco/mujoco.h>

#include "app/studio/session.h"
#include "render/ankle_scene.h"
#include "render/overlay.h"

namespace has::studio {

// Where the view looks from: the MJCF camera `camera` (-1: the free camera, placed by
// the rest). The defaults frame the ankle like the MJCF's "side" camera, aimed a little
// low so that it sits clear of the overlay's torque bars (down to 1024x640).
struct CameraPose {
  int camera = -1;
  double azimuth = 90.0, elevation = -5.0, distance = 4.0;
  double lookat[3] = {0.0, 0.0, 0.05};
};

struct ViewOptions {
  bool ghosts = true;
  bool trace = true;
  bool overlay = true;
};

class StudioView {
 public:
  // offscreen: draw into MuJoCo's offscreen framebuffer of width x height (headless);
  // else into the window's framebuffer.
  StudioView(bool offscreen, int width, int height);
  ~StudioView();
  StudioView(const StudioView&) = delete;
  StudioView& operator=(const StudioView&) = delete;

  // Follows the session's model and plant (see above). Called by render().
  void sync(const StudioSession& session);
  // Binds the framebuffer the studio draws into (offscreen or the window's).
  void bind_framebuffer();
  // The overlay's text goes to `text` (MuJoCo's own if null; render/overlay_text.h).
  void render(StudioSession& session, const mjrRect& viewport, const ViewOptions& options,
              OverlayText* text = nullptr);

  // Mouse, in units of the viewport height (MuJoCo's convention): button 0 left
  // (rotate), 1 right (pan), 2 middle (zoom); shift turns rotation and panning
  // horizontal.
  void drag_camera(int button, bool shift, double dx, double dy);
  void scroll(double dy);
  // Double-click at (relx, rely) in [0, 1] from the viewport's bottom left: selects the
  // body under the cursor (the world and empty space deselect). Returns its name.
  std::string select(StudioSession& session, double relx, double rely, double aspect);
  // Ctrl-drag: starts (selecting the body under the cursor if none is), moves and ends
  // a perturbation; rotate = a torque (left button), else a force (right button).
  void begin_perturb(StudioSession& session, bool rotate, double relx, double rely, double aspect);
  void move_perturb(StudioSession& session, bool rotate, double dx, double dy);
  void end_perturb(StudioSession& session);
  bool perturbing() const { return perturb_.active != 0; }
  std::string selected_name() const;

  void set_camera(double azimuth, double elevation, double distance);
  void reset_camera();
  // [ and ]: through the free camera and the MJCF's cameras, by `step` (+1 or -1).
  void cycle_camera(int step);
  std::string camera_name() const;  // "free camera" or "camera NAME"
  void clear_selection();           // Esc
  CameraPose camera_pose() const;
  void set_camera_pose(const CameraPose& pose);  // an MJCF camera the model lacks: the free one

  const mjrContext& context() const { return con_; }

 private:
  void rebuild(const StudioSession& session);
  mjData* shown_data(StudioSession& session);
  Eigen::Vector3d tip_at(double theta, double front);  // front: towards -y, metres
  void add_trace(const std::vector<double>& thetas, const Rgba& colour, double width, double front);
  void add_perturbation_marker(const mjData* d);
  void highlight_selection();
  OverlayInfo overlay_info(const StudioSession& session) const;

  bool offscreen_;
  int width_, height_;
  int model_generation_ = -1, plant_generation_ = -1;
  ModelPtr model_;         // display copy of the session's plant model
  DataPtr idle_;           // the start state, shown before the first plan
  DataPtr kinematics_;     // scratch for the foot tip of a given angle
  std::unique_ptr<AnkleScene> scene_;
  mjrContext con_;
  bool con_made_ = false;
  OverlayPainter overlay_;
  mjvCamera camera_;
  int camera_index_ = -1;  // -1: the free camera; else the MJCF camera of that id
  mjvOption option_;
  mjvPerturb perturb_;
  int joint_ = -1, foot_ = -1;
  // The skybox's mean colour, shown by a backdrop instead (render/backdrop.h); nullopt:
  // the model has no skybox.
  std::optional<std::array<float, 3>> sky_rgb_;
};

}  // namespace has::studio
