// The ankle as MuJoCo's abstract scene (mjvScene), seen from the MJCF camera "side",
// with the state made visible in the geometry. No OpenGL here: AnkleRenderer
// (render/frame_renderer.h) turns the scene into pixels.
//
// On top of mjv_updateScene, update() edits the scene's geoms (never the mjModel):
//  - muscles "muscle1", "muscle2": colour from pale (P = 0) to saturated orange-red
//    (P = 1) and thicker with the pressure act[0], act[1]; grey while their string is
//    slack (h_k < 0.5, h from has::joint_torques), since they then exert no force;
//  - strings "string1", "string2": redrawn from the tendon's wrap points, with the
//    part on the pulley as an arc instead of MuJoCo's chord; solid and dark while
//    taut, pale and dashed while slack;
//  - motor housing "motor_housing": from muted to bright glowing green with
//    |tau_m| / (the largest motor torque the voltage bound allows); and, since the
//    housing sits behind the pulley and the shank, a green arc arrow around the joint
//    whose sweep grows with |tau_m| (270 degrees at full torque) and points its way;
//  - pulley "pulley": more transparent, so the motor behind it shows;
//  - target marker "target": turned about the joint to the given target angle;
//  - ghosts: transparent copies of the link and foot at future angles (the plan).
// Geoms the model does not have are simply not styled.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "model/plant_parameters.h"
#include "render/render_error.h"

namespace has {

using Rgba = std::array<float, 4>;

// The colour code (inputs clamped to [0, 1]); exposed for tests and for legends.
Rgba muscle_rgba(double pressure);      // pale peach (P = 0) -> orange-red (P = 1)
Rgba slack_muscle_rgba();               // grey: the muscle's string is slack
Rgba motor_rgba(double level);          // level = |tau_m| / tau_m_full
Rgba taut_string_rgba();
Rgba slack_string_rgba();
Rgba ghost_rgba();                      // transparent link of the plan

class AnkleScene {
 public:
  // At most this many ghosts are drawn; longer lists are thinned evenly (keeping the
  // last angle, where the plan ends).
  static constexpr int kMaxGhosts = 16;

  // The model must outlive the scene and have a camera named "side" (else RenderError).
  // The plant parameters (for the string flags and the motor's torque scale) are read
  // now: call refresh_parameters() after write_plant_parameters() on the model.
  explicit AnkleScene(const mjModel* m, int maxgeom = 2000);
  ~AnkleScene();
  AnkleScene(const AnkleScene&) = delete;
  AnkleScene& operator=(const AnkleScene&) = delete;

  void refresh_parameters();

  // Rebuilds the scene for the state (qpos, qvel, act) in d. Positions are recomputed
  // from qpos on a private mjData (mj_fwdPosition), so d may come straight from
  // mj_step or from write_state without mj_forward. target_theta moves the target
  // marker (nullopt: leave it where the MJCF puts it, theta = 0).
  void update(const mjData* d, const std::vector<double>& ghost_thetas = {},
              std::optional<double> target_theta = std::nullopt);

  mjvScene* scene() { return &scene_; }
  const mjModel* model() const { return m_; }
  // The state's angle as last drawn.
  double theta() const { return theta_; }

 private:
  struct Ids {
    int joint = -1, link_body = -1;
    int muscle[2] = {-1, -1}, string[2] = {-1, -1};
    int motor_housing = -1, target = -1, link = -1, foot = -1, pulley = -1;
  };

  void style_geoms(const double h[2], double motor_level);
  void draw_strings(const double h[2]);
  std::vector<std::vector<Eigen::Vector3d>> string_path(int tendon, double lift) const;
  void add_motor_arc(double signed_level);
  void add_ghosts(const std::vector<double>& ghost_thetas);
  void turn_target(double target_theta);
  mjvGeom* add_geom();  // nullptr when the scene is full

  const mjModel* m_;
  mjData* d_ = nullptr;  // private copy of the state for the kinematics
  PlantParameters params_;
  double tau_m_full_ = 1.0;
  Ids ids_;
  mjvScene scene_;
  mjvOption option_;
  mjvCamera camera_;
  mjvPerturb perturb_;
  double theta_ = 0.0;
};

}  // namespace has
