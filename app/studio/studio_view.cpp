#include "app/studio/studio_view.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "ankle/trajectory.h"
#include "model/reference_dynamics.h"
#include "app/studio/trace_path.h"
#include "app/studio/ui_text.h"
#include "render/backdrop.h"
#include "render/render_error.h"

namespace has::studio {
namespace {

using Vec3 = Eigen::Vector3d;

// Trace colours: the plan in the ghosts' blue, the executed path in a warm orange.
constexpr Rgba kPlannedTrace = {0.20f, 0.45f, 0.95f, 0.9f};
constexpr Rgba kExecutedTrace = {0.90f, 0.35f, 0.05f, 1.0f};
// The foot tip is about 0.77 m from the joint: a 0.1 rad chord strays 1 mm from its arc
// (a third of a pixel at the default zoom), and a swing of 0.003 rad (2 mm) is at rest.
constexpr double kTraceChordRad = 0.1;
constexpr double kTraceRestRad = 0.003;
constexpr int kGhostEverySteps = 10;  // a ghost per tenth of a second at dt = 0.01
constexpr int kMaxGeoms = 4000;
constexpr int kViewSlices = 16, kViewStacks = 8;  // MuJoCo's defaults: 28 and 16

// The free camera that frames the ankle like the MJCF's "side" camera, aimed a little
// low so the ankle sits in the upper part of the view, clear of the overlay's torque
// bars along the bottom (down to the 1024x640 window).
void frame_ankle(mjvCamera* cam) {
  const CameraPose home;  // its defaults are this framing
  cam->type = mjCAMERA_FREE;
  for (int k = 0; k < 3; ++k) cam->lookat[k] = home.lookat[k];
  cam->azimuth = home.azimuth;
  cam->elevation = home.elevation;
  cam->distance = home.distance;
}

}  // namespace

StudioView::StudioView(bool offscreen, int width, int height)
    : offscreen_(offscreen), width_(width), height_(height) {
  mjr_defaultContext(&con_);
  mjv_defaultOption(&option_);
  std::fill(std::begin(option_.sitegroup), std::end(option_.sitegroup), mjtByte{0});
  mjv_defaultPerturb(&perturb_);
  mjv_defaultCamera(&camera_);
  frame_ankle(&camera_);
}

StudioView::~StudioView() {
  if (con_made_) mjr_freeContext(&con_);
}

void StudioView::rebuild(const StudioSession& session) {
  if (con_made_) mjr_freeContext(&con_);
  con_made_ = false;
  scene_.reset();
  model_.reset(mj_copyModel(nullptr, session.plant_model()));
  if (!model_) throw RenderError("view: could not copy the model");
  // Software rendering pays for every pixel of MuJoCo's offscreen buffer: make it the
  // frame's size when drawing offscreen, and small when drawing into a window.
  model_->vis.global.offwidth = offscreen_ ? width_ : 256;
  model_->vis.global.offheight = offscreen_ ? height_ : 256;
  model_->vis.quality.offsamples = 0;
  // Software GL transforms and lights every vertex on the drawing thread: at MuJoCo's
  // default tessellation (28 slices, 16 stacks) the view's capsules and cylinders were
  // about half of the frame's CPU time. Half as many slices and stacks look the same
  // at the view's size and drew the idle window frame in 15 to 18 ms instead of 25.
  model_->vis.quality.numslices = std::min(model_->vis.quality.numslices, kViewSlices);
  model_->vis.quality.numstacks = std::min(model_->vis.quality.numstacks, kViewStacks);
  idle_.reset(mj_makeData(model_.get()));
  kinematics_.reset(mj_makeData(model_.get()));
  scene_ = std::make_unique<AnkleScene>(model_.get(), kMaxGeoms);
  // The skybox costs software rendering more than the rest of the scene; a backdrop of
  // its mean colour looks nearly the same (render/backdrop.h).
  sky_rgb_ = skybox_mean_rgb(model_.get());
  if (sky_rgb_) scene_->scene()->flags[mjRND_SKYBOX] = 0;
  // The view takes about two thirds of the frame's height: the overlay's text at 100 %
  // up to full HD, larger beyond.
  mjr_makeContext(model_.get(), &con_, height_ > 1100 ? mjFONTSCALE_150 : mjFONTSCALE_100);
  con_made_ = true;
  if (offscreen_ && (con_.offFBO == 0 || con_.offWidth < width_ || con_.offHeight < height_))
    throw RenderError("view: MuJoCo could not allocate a " + std::to_string(width_) + "x" +
                      std::to_string(height_) + " offscreen framebuffer");
  bind_framebuffer();
  joint_ = model_->njnt > 0 ? 0 : -1;
  foot_ = mj_name2id(model_.get(), mjOBJ_GEOM, "foot");
  mjv_defaultPerturb(&perturb_);
  model_generation_ = session.model_generation();
  plant_generation_ = session.plant_generation();
}

void StudioView::sync(const StudioSession& session) {
  if (model_generation_ != session.model_generation() || !model_) rebuild(session);
  if (plant_generation_ != session.plant_generation()) {
    write_plant_parameters(read_plant_parameters(session.plant_model()), model_.get());
    scene_->refresh_parameters();
    plant_generation_ = session.plant_generation();
  }
}

void StudioView::bind_framebuffer() {
  if (con_made_) mjr_setBuffer(offscreen_ ? mjFB_OFFSCREEN : mjFB_WINDOW, &con_);
}

mjData* StudioView::shown_data(StudioSession& session) {
  if (session.sim().started()) return session.sim().data();
  // Before the first plan: the start of the settings, at rest.
  mj_resetData(model_.get(), idle_.get());
  write_state(model_.get(), session.settings().x0, idle_.get());
  mj_forward(model_.get(), idle_.get());
  return idle_.get();
}

Vec3 StudioView::tip_at(double theta, double front) {
  mjData* d = kinematics_.get();
  if (joint_ >= 0) d->qpos[model_->jnt_qposadr[joint_]] = theta;
  mj_kinematics(model_.get(), d);
  if (foot_ < 0) {
    const int body = joint_ >= 0 ? model_->jnt_bodyid[joint_] : 0;
    return Vec3(d->xipos[3 * body], d->xipos[3 * body + 1], d->xipos[3 * body + 2]);
  }
  // Just beyond the foot's end and in front of it, so the line is not hidden inside.
  const mjtNum local[3] = {model_->geom_size[3 * foot_] + 0.03, -0.1 - front, 0.0};
  mjtNum world[3];
  mju_rotVecMat(world, local, d->geom_xmat + 9 * foot_);
  return Vec3(d->geom_xpos[3 * foot_] + world[0], d->geom_xpos[3 * foot_ + 1] + world[1],
              d->geom_xpos[3 * foot_ + 2] + world[2]);
}

void StudioView::add_trace(const std::vector<double>& thetas, const Rgba& colour, double width, double front) {
  mjvScene* scn = scene_->scene();
  const std::vector<double> angles = arc_trace_angles(thetas, kTraceChordRad, kTraceRestRad);
  if (angles.size() < 2) return;
  Vec3 previous = tip_at(angles.front(), front);
  for (std::size_t i = 1; i < angles.size() && scn->ngeom < scn->maxgeom; ++i) {
    const Vec3 p = tip_at(angles[i], front);
    // Lines, not capsules: a capsule is hundreds of triangles, and a few hundred of
    // them more than halved the frame rate under software rendering (measured).
    mjvGeom* g = scn->geoms + scn->ngeom++;
    mjv_initGeom(g, mjGEOM_LINE, nullptr, nullptr, nullptr, colour.data());
    mjv_makeConnector(g, mjGEOM_LINE, width, previous[0], previous[1], previous[2], p[0], p[1], p[2]);
    g->objtype = mjOBJ_UNKNOWN;
    g->objid = -1;
    g->category = mjCAT_DECOR;
    g->segid = scn->ngeom - 1;
    g->emission = 0.3f;
    previous = p;
  }
}

void StudioView::add_perturbation_marker(const mjData* d) {
  if (!perturb_.active || perturb_.select <= 0) return;
  mjvScene* scn = scene_->scene();
  const int b = perturb_.select;
  mjtNum from[3];
  mju_rotVecMat(from, perturb_.localpos, d->xmat + 9 * b);
  mju_addTo3(from, d->xpos + 3 * b);
  const float pink[4] = {1.0f, 0.3f, 0.6f, 1.0f};
  if (scn->ngeom + 2 > scn->maxgeom) return;
  mjvGeom* line = scn->geoms + scn->ngeom++;
  mjv_initGeom(line, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, pink);
  mjv_makeConnector(line, mjGEOM_CAPSULE, 0.01, from[0], from[1], from[2], perturb_.refpos[0],
                    perturb_.refpos[1], perturb_.refpos[2]);
  line->category = mjCAT_DECOR;
  mjvGeom* ball = scn->geoms + scn->ngeom++;
  const mjtNum size[3] = {0.035, 0.035, 0.035};
  mjv_initGeom(ball, mjGEOM_SPHERE, size, perturb_.refpos, nullptr, pink);
  ball->category = mjCAT_DECOR;
}

void StudioView::highlight_selection() {
  if (perturb_.select <= 0) return;
  mjvScene* scn = scene_->scene();
  for (int i = 0; i < scn->ngeom; ++i) {
    mjvGeom& g = scn->geoms[i];
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < model_->ngeom &&
        model_->geom_bodyid[g.objid] == perturb_.select)
      g.emission = std::max(g.emission, 0.35f);
  }
}

OverlayInfo StudioView::overlay_info(const StudioSession& session) const {
  OverlayInfo info;
  const Scenario& s = session.settings();
  info.title = (s.name.empty() ? std::string("ankle") : s.name) + " - " +
               std::string(to_string(s.actuators)) + " - " + run_mode_label(s.run.mode);
  info.target_theta = s.x_des[kTheta];
  if (const auto plan = session.plan()) info.cost = plan->result.best.cost;
  const LiveSimulation& sim = session.sim();
  if (!sim.started()) return info;
  info.time = sim.time();
  const std::vector<ExecutedStep>& h = sim.history();
  // The figure shows the last few seconds; older samples would only cost time.
  const double from = sim.time() - OverlayStyle{}.history_window - 0.1;
  for (const ExecutedStep& step : h) {
    if (step.t < from) continue;
    info.history_t.push_back(step.t);
    info.history_tau_a.push_back(step.torques.tau_a);
    info.history_tau_m.push_back(step.torques.tau_m);
  }
  if (!h.empty()) {
    info.tau_a = h.back().torques.tau_a;
    info.tau_m = h.back().torques.tau_m;
  }
  return info;
}

void StudioView::render(StudioSession& session, const mjrRect& viewport, const ViewOptions& options,
                        OverlayText* text) {
  sync(session);
  if (viewport.width <= 0 || viewport.height <= 0) return;
  mjData* d = shown_data(session);
  const LiveSimulation& sim = session.sim();

  std::vector<double> ghosts;
  if (options.ghosts && sim.started()) {
    const Trajectory& plan = sim.active_plan();
    const int j0 = sim.step_index() - sim.active_offset();
    for (int j = std::max(0, j0) + kGhostEverySteps; j < static_cast<int>(plan.states.size());
         j += kGhostEverySteps)
      ghosts.push_back(plan.states[j][kTheta]);
  }
  scene_->update(d, ghosts, session.settings().x_des[kTheta]);
  mjv_updateCamera(model_.get(), d, &camera_, scene_->scene());
  if (sky_rgb_)
    add_backdrop(scene_->scene(), static_cast<double>(viewport.width) / viewport.height,
                 backdrop_rgba(scene_->scene(), *sky_rgb_));

  if (options.trace && sim.started()) {
    std::vector<double> planned, executed;
    for (const State& x : sim.active_plan().states) planned.push_back(x[kTheta]);
    for (const ExecutedStep& step : sim.history()) executed.push_back(step.x[kTheta]);
    executed.push_back(sim.state()[kTheta]);
    // Line widths in pixels; the executed path a little nearer the default camera, so
    // that it stays visible where it follows the plan exactly.
    add_trace(planned, kPlannedTrace, 3.0, 0.0);
    add_trace(executed, kExecutedTrace, 3.0, 0.02);
  }
  highlight_selection();
  add_perturbation_marker(d);

  bind_framebuffer();
  mjr_render(viewport, scene_->scene(), &con_);
  if (options.overlay) {
    OverlayScene facts;
    facts.theta = scene_->theta();
    facts.ghosts = !ghosts.empty();
    overlay_.draw(overlay_info(session), facts, viewport, con_, text);
  }
  // mjr_render may leave another texture unit active (shadows, skybox, reflections);
  // ImGui's OpenGL2 back-end draws on unit 0 and shows nothing otherwise.
  glActiveTexture(GL_TEXTURE0);
}

void StudioView::drag_camera(int button, bool shift, double dx, double dy) {
  if (!scene_ || camera_index_ >= 0) return;  // a fixed camera does not move
  int action = mjMOUSE_ZOOM;
  if (button == 0) action = shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V;
  if (button == 1) action = shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V;
  mjv_moveCamera(model_.get(), action, dx, dy, scene_->scene(), &camera_);
}

void StudioView::scroll(double dy) {
  if (scene_) mjv_moveCamera(model_.get(), mjMOUSE_ZOOM, 0.0, -0.05 * dy, scene_->scene(), &camera_);
}

std::string StudioView::select(StudioSession& session, double relx, double rely, double aspect) {
  if (!scene_) return {};
  mjData* d = shown_data(session);
  mjtNum point[3];
  int geom = -1, skin = -1;
  const int body = mjv_select(model_.get(), d, &option_, aspect, relx, rely, scene_->scene(), point,
                              &geom, &skin);
  if (body <= 0) {
    perturb_.select = 0;
    return {};
  }
  perturb_.select = body;
  perturb_.skinselect = -1;
  // The clicked point in the body's frame: where the perturbation spring attaches.
  mjtNum offset[3];
  mju_sub3(offset, point, d->xpos + 3 * body);
  mju_mulMatTVec(perturb_.localpos, d->xmat + 9 * body, offset, 3, 3);
  return selected_name();
}

void StudioView::begin_perturb(StudioSession& session, bool rotate, double relx, double rely,
                               double aspect) {
  if (!scene_ || !session.sim().started()) return;
  if (perturb_.select <= 0) select(session, relx, rely, aspect);
  if (perturb_.select <= 0) return;
  perturb_.active = rotate ? mjPERT_ROTATE : mjPERT_TRANSLATE;
  mjv_initPerturb(model_.get(), session.sim().data(), scene_->scene(), &perturb_);
  session.sim().set_perturbation(perturb_);
}

void StudioView::move_perturb(StudioSession& session, bool rotate, double dx, double dy) {
  if (!perturb_.active || !session.sim().started()) return;
  const int action = rotate ? mjMOUSE_ROTATE_V : mjMOUSE_MOVE_V;
  mjv_movePerturb(model_.get(), session.sim().data(), action, dx, dy, scene_->scene(), &perturb_);
  session.sim().set_perturbation(perturb_);
}

void StudioView::end_perturb(StudioSession& session) {
  perturb_.active = 0;
  session.sim().set_perturbation(std::nullopt);
}

std::string StudioView::selected_name() const {
  if (!model_ || perturb_.select <= 0 || perturb_.select >= model_->nbody) return {};
  const char* name = mj_id2name(model_.get(), mjOBJ_BODY, perturb_.select);
  return name ? name : "body " + std::to_string(perturb_.select);
}

void StudioView::set_camera(double azimuth, double elevation, double distance) {
  camera_index_ = -1;
  camera_.type = mjCAMERA_FREE;
  camera_.azimuth = azimuth;
  camera_.elevation = elevation;
  camera_.distance = std::max(0.1, distance);
}

void StudioView::reset_camera() {
  camera_index_ = -1;
  frame_ankle(&camera_);
}

void StudioView::cycle_camera(int step) {
  const int count = model_ ? model_->ncam + 1 : 1;  // the free camera first
  camera_index_ = ((camera_index_ + 1 + step) % count + count) % count - 1;
  if (camera_index_ < 0) {
    camera_.type = mjCAMERA_FREE;
  } else {
    camera_.type = mjCAMERA_FIXED;
    camera_.fixedcamid = camera_index_;
  }
}

std::string StudioView::camera_name() const {
  if (camera_index_ < 0 || !model_) return "free camera";
  const char* name = mj_id2name(model_.get(), mjOBJ_CAMERA, camera_index_);
  return std::string("camera ") + (name ? name : std::to_string(camera_index_));
}

CameraPose StudioView::camera_pose() const {
  CameraPose p;
  p.camera = camera_index_;
  p.azimuth = camera_.azimuth;
  p.elevation = camera_.elevation;
  p.distance = camera_.distance;
  for (int k = 0; k < 3; ++k) p.lookat[k] = camera_.lookat[k];
  return p;
}

void StudioView::set_camera_pose(const CameraPose& pose) {
  camera_.azimuth = pose.azimuth;
  camera_.elevation = pose.elevation;
  camera_.distance = std::max(0.1, pose.distance);
  for (int k = 0; k < 3; ++k) camera_.lookat[k] = pose.lookat[k];
  const bool fixed = model_ && pose.camera >= 0 && pose.camera < model_->ncam;
  camera_index_ = fixed ? pose.camera : -1;
  camera_.type = fixed ? mjCAMERA_FIXED : mjCAMERA_FREE;
  if (fixed) camera_.fixedcamid = pose.camera;
}

void StudioView::clear_selection() {
  perturb_.select = 0;
  perturb_.active = 0;
}

}  // namespace has::studio
