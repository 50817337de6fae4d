#include "render/ankle_scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include <Eigen/Geometry>

#include "model/ankle_model.h"
#include "model/plant_types.h"
#include "model/reference_dynamics.h"

namespace has {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

double clamp01(double v) { return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0; }

Rgba mix(const Rgba& a, const Rgba& b, double t) {
  const float s = static_cast<float>(clamp01(t));
  return {a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2]),
          a[3] + s * (b[3] - a[3])};
}

void set_rgba(mjvGeom* g, const Rgba& c) { std::copy(c.begin(), c.end(), g->rgba); }

Vec3 to_vec(const float* p) { return Vec3(p[0], p[1], p[2]); }
Vec3 to_vec(const mjtNum* p) { return Vec3(p[0], p[1], p[2]); }

Mat3 geom_mat(const mjvGeom& g) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = g.mat[3 * i + j];
  return r;
}

// Turns a scene geom about the line through `anchor` along `axis` by `angle`.
void turn_geom(mjvGeom* g, const Vec3& anchor, const Vec3& axis, double angle) {
  const Mat3 rot = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  const Vec3 pos = anchor + rot * (to_vec(g->pos) - anchor);
  const Mat3 mat = rot * geom_mat(*g);
  for (int i = 0; i < 3; ++i) {
    g->pos[i] = static_cast<float>(pos[i]);
    for (int j = 0; j < 3; ++j) g->mat[3 * i + j] = static_cast<float>(mat(i, j));
  }
}

int name_id(const mjModel* m, mjtObj type, const char* name) { return mj_name2id(m, type, name); }

// String display: radius while taut and slack, dash and gap lengths (metres).
constexpr double kTautStringWidth = 0.012;
constexpr double kSlackStringWidth = 0.009;
constexpr double kDash = 0.05;
constexpr double kGap = 0.035;
constexpr double kArcStep = 10.0 * std::numbers::pi / 180.0;  // arc resolution on the pulley
constexpr double kMuscleSwell = 0.45;             // radius grows by 45 % at P = 1
constexpr double kSameAngle = 1e-9;
// The pulley is drawn more transparent than the MJCF's 0.55 so that the motor
// housing behind it, and its tint, show through.
constexpr float kPulleyAlpha = 0.3f;
// The motor's torque as a green arc around the joint in front of the pulley: its
// sweep grows with |tau_m| (270 degrees at full torque), it points the torque's way.
constexpr double kMotorArcRadius = 0.2;
constexpr double kMotorArcFront = 0.12;
constexpr double kMotorArcMax = 1.5 * std::numbers::pi;

}  // namespace

Rgba muscle_rgba(double pressure) {
  return mix({0.97f, 0.87f, 0.76f, 1.0f}, {0.92f, 0.20f, 0.04f, 1.0f}, pressure);
}
Rgba slack_muscle_rgba() { return {0.60f, 0.60f, 0.62f, 1.0f}; }
Rgba motor_rgba(double level) {
  return mix({0.50f, 0.58f, 0.53f, 1.0f}, {0.05f, 0.90f, 0.25f, 1.0f}, level);
}
Rgba taut_string_rgba() { return {0.10f, 0.10f, 0.12f, 1.0f}; }
Rgba slack_string_rgba() { return {0.55f, 0.58f, 0.64f, 1.0f}; }
Rgba ghost_rgba() { return {0.35f, 0.60f, 1.00f, 0.22f}; }

AnkleScene::AnkleScene(const mjModel* m, int maxgeom) : m_(m) {
  if (m == nullptr) throw RenderError("ankle scene: no model");
  const int camera = name_id(m, mjOBJ_CAMERA, "side");
  if (camera < 0) throw RenderError("ankle scene: the model has no camera named \"side\"");
  if (maxgeom < m->ngeom + 100)
    throw RenderError("ankle scene: maxgeom " + std::to_string(maxgeom) +
                      " is too small for a model of " + std::to_string(m->ngeom) + " geoms");

  ids_.joint = m->njnt > 0 ? 0 : -1;
  if (int j = name_id(m, mjOBJ_JOINT, "ankle"); j >= 0) ids_.joint = j;
  ids_.link_body = ids_.joint >= 0 ? m->jnt_bodyid[ids_.joint] : -1;
  ids_.muscle[0] = name_id(m, mjOBJ_GEOM, "muscle1");
  ids_.muscle[1] = name_id(m, mjOBJ_GEOM, "muscle2");
  ids_.string[0] = name_id(m, mjOBJ_TENDON, "string1");
  ids_.string[1] = name_id(m, mjOBJ_TENDON, "string2");
  ids_.motor_housing = name_id(m, mjOBJ_GEOM, "motor_housing");
  ids_.target = name_id(m, mjOBJ_GEOM, "target");
  ids_.link = name_id(m, mjOBJ_GEOM, "link");
  ids_.foot = name_id(m, mjOBJ_GEOM, "foot");
  ids_.pulley = name_id(m, mjOBJ_GEOM, "pulley");

  d_ = mj_makeData(m);
  if (d_ == nullptr) throw RenderError("ankle scene: could not allocate mjData");
  refresh_parameters();

  mjv_defaultScene(&scene_);
  mjv_makeScene(m, &scene_, maxgeom);
  mjv_defaultOption(&option_);
  // Sites are anchors and side sites of the strings: clutter in a picture.
  std::fill(std::begin(option_.sitegroup), std::end(option_.sitegroup), mjtByte{0});
  mjv_defaultPerturb(&perturb_);
  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FIXED;
  camera_.fixedcamid = camera;
}

AnkleScene::~AnkleScene() {
  mjv_freeScene(&scene_);
  mj_deleteData(d_);
}

void AnkleScene::refresh_parameters() {
  params_ = read_plant_parameters(m_);
  // Largest motor torque the voltage bound |vm| <= 1 allows (steady current).
  double full = params_.ki * (1.0 + std::abs(params_.vc)) / params_.Rm;
  if (std::isfinite(params_.tau_m_max)) full = std::min(full, params_.tau_m_max);
  tau_m_full_ = full > 0.0 && std::isfinite(full) ? full : 1.0;
}

void AnkleScene::update(const mjData* d, const std::vector<double>& ghost_thetas,
                        std::optional<double> target_theta) {
  if (d == nullptr) throw RenderError("ankle scene: no mjData");
  d_->time = d->time;
  std::copy(d->qpos, d->qpos + m_->nq, d_->qpos);
  std::copy(d->qvel, d->qvel + m_->nv, d_->qvel);
  std::copy(d->act, d->act + m_->na, d_->act);
  std::copy(d->ctrl, d->ctrl + m_->nu, d_->ctrl);
  mj_fwdPosition(m_, d_);  // kinematics and tendon paths for this qpos

  theta_ = ids_.joint >= 0 ? d_->qpos[m_->jnt_qposadr[ids_.joint]] : 0.0;
  const State x = read_state(m_, d_);
  const JointTorques t = joint_torques(params_, x);
  const double h[2] = {t.h1, t.h2};

  mjv_updateScene(m_, d_, &option_, &perturb_, &camera_, mjCAT_ALL, &scene_);
  style_geoms(h, std::abs(t.tau_m) / tau_m_full_);
  draw_strings(h);
  add_motor_arc(t.tau_m / tau_m_full_);
  if (target_theta) turn_target(*target_theta);
  add_ghosts(ghost_thetas);
}

mjvGeom* AnkleScene::add_geom() {
  if (scene_.ngeom >= scene_.maxgeom) return nullptr;
  mjvGeom* g = scene_.geoms + scene_.ngeom;
  std::memset(g, 0, sizeof(mjvGeom));
  mjv_initGeom(g, mjGEOM_NONE, nullptr, nullptr, nullptr, nullptr);
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->category = mjCAT_DECOR;
  g->segid = scene_.ngeom;
  ++scene_.ngeom;
  return g;
}

void AnkleScene::style_geoms(const double h[2], double motor_level) {
  for (int i = 0; i < scene_.ngeom; ++i) {
    mjvGeom& g = scene_.geoms[i];
    if (g.objtype != mjOBJ_GEOM || g.objid < 0) continue;
    for (int k = 0; k < 2; ++k) {
      if (g.objid != ids_.muscle[k]) continue;
      const double p = clamp01(d_->act[k]);
      set_rgba(&g, h[k] >= 0.5 ? muscle_rgba(p) : slack_muscle_rgba());
      // A pneumatic muscle bulges when inflated.
      const float radius = static_cast<float>(m_->geom_size[3 * g.objid] * (1.0 + kMuscleSwell * p));
      if (g.type == mjGEOM_CAPSULE || g.type == mjGEOM_CYLINDER) g.size[0] = g.size[1] = radius;
      g.emission = static_cast<float>(h[k] >= 0.5 ? 0.25 * p : 0.0);
    }
    if (g.objid == ids_.pulley) g.rgba[3] = std::min(g.rgba[3], kPulleyAlpha);
    if (g.objid == ids_.motor_housing) {
      const double level = clamp01(motor_level);
      set_rgba(&g, motor_rgba(level));
      g.emission = static_cast<float>(0.6 * level);
    }
  }
}

void AnkleScene::draw_strings(const double h[2]) {
  // Drop MuJoCo's own tendon segments of the two strings.
  int kept = 0;
  for (int i = 0; i < scene_.ngeom; ++i) {
    const mjvGeom& g = scene_.geoms[i];
    const bool string = g.objtype == mjOBJ_TENDON &&
                        (g.objid == ids_.string[0] || g.objid == ids_.string[1]) && g.objid >= 0;
    if (!string) scene_.geoms[kept++] = g;
  }
  scene_.ngeom = kept;

  for (int k = 0; k < 2; ++k) {
    const int id = ids_.string[k];
    if (id < 0) continue;
    const bool taut = h[k] >= 0.5;
    const double width = taut ? kTautStringWidth : kSlackStringWidth;
    const Rgba colour = taut ? taut_string_rgba() : slack_string_rgba();

    const std::vector<std::vector<Vec3>> paths = string_path(id, width);
    auto segment = [&](const Vec3& a, const Vec3& b) {
      if ((b - a).norm() < 1e-9) return;
      mjvGeom* g = add_geom();
      if (g == nullptr) return;
      mjv_makeConnector(g, mjGEOM_CAPSULE, width, a[0], a[1], a[2], b[0], b[1], b[2]);
      set_rgba(g, colour);
      g->objtype = mjOBJ_TENDON;  // still the string, for anyone looking for it
      g->objid = id;
      g->category = mjCAT_DYNAMIC;
    };
    for (const auto& path : paths) {
      double phase = 0.0;  // distance into the current dash + gap period
      for (std::size_t s = 0; s + 1 < path.size(); ++s) {
        const Vec3 a = path[s], b = path[s + 1];
        const double len = (b - a).norm();
        if (taut) {
          segment(a, b);
          continue;
        }
        double at = 0.0;
        while (at < len) {
          const bool in_dash = phase < kDash;
          const double left = (in_dash ? kDash : kDash + kGap) - phase;
          const double step = std::min(left, len - at);
          if (in_dash) segment(a + (b - a) * (at / len), a + (b - a) * ((at + step) / len));
          at += step;
          phase += step;
          if (phase >= kDash + kGap - 1e-12) phase = 0.0;
        }
      }
    }
  }
}

// The string's path as polylines, pushed out by `lift` where it lies on a wrapping
// geom. A site - cylinder - site string (the ankle's) is wrapped here in the
// cylinder's plane: straight from the first site to its tangent point on the side
// of the side site, along the rim, straight to the last site; straight through
// when that line clears the cylinder. (MuJoCo's own solution for this MJCF goes
// over the top of the pulley, because the anchors sit on the rim and it picks the
// arc whose middle is nearest the side site.) Other tendons: MuJoCo's wrap points,
// with the stretch between two points on one geom drawn as an arc.
std::vector<std::vector<Vec3>> AnkleScene::string_path(int tendon, double lift) const {
  const int adr = m_->tendon_adr[tendon], num = m_->tendon_num[tendon];
  if (num == 3 && m_->wrap_type[adr] == mjWRAP_SITE && m_->wrap_type[adr + 2] == mjWRAP_SITE &&
      m_->wrap_type[adr + 1] == mjWRAP_CYLINDER) {
    const int geom = m_->wrap_objid[adr + 1];
    const int side = static_cast<int>(m_->wrap_prm[adr + 1]);
    const Vec3 p = to_vec(d_->site_xpos + 3 * m_->wrap_objid[adr]);
    const Vec3 a = to_vec(d_->site_xpos + 3 * m_->wrap_objid[adr + 2]);
    const Vec3 c = to_vec(d_->geom_xpos + 3 * geom);
    const mjtNum* xm = d_->geom_xmat + 9 * geom;
    const Vec3 z(xm[2], xm[5], xm[8]);
    const double radius = m_->geom_size[3 * geom];
    Vec3 ref = side >= 0 ? to_vec(d_->site_xpos + 3 * side) - c : p - c;
    ref -= ref.dot(z) * z;
    if (ref.norm() < 1e-12) ref = Vec3(xm[0], xm[3], xm[6]);
    const Vec3 e1 = ref.normalized(), e2 = z.cross(e1);
    auto angle_of = [&](const Vec3& v) { return std::atan2((v - c).dot(e2), (v - c).dot(e1)); };
    auto planar = [&](const Vec3& v) {
      const Vec3 r = v - c;
      return std::hypot(r.dot(e1), r.dot(e2));
    };
    const double dp = planar(p), da = planar(a);
    const double off_p = dp > radius ? std::acos(radius / dp) : 0.0;
    const double off_a = da > radius ? std::acos(radius / da) : 0.0;
    // Wrap direction s (+1 counter-clockwise about z): the one whose first tangent
    // point is nearer the side site (angle 0 in this frame).
    double best = 1e9, t_p = 0.0, t_a = 0.0, sweep = 0.0;
    int dir = 1;
    for (int s : {1, -1}) {
      const double tp = std::remainder(angle_of(p) + s * off_p, 2.0 * std::numbers::pi);
      if (std::abs(tp) < best) {
        best = std::abs(tp);
        dir = s;
        t_p = tp;
        t_a = angle_of(a) - s * off_a;
      }
    }
    sweep = std::fmod(dir * (t_a - t_p), 2.0 * std::numbers::pi);
    if (sweep < 0.0) sweep += 2.0 * std::numbers::pi;
    // Does the straight line clear the cylinder (in its plane)?
    const Eigen::Vector2d p2((p - c).dot(e1), (p - c).dot(e2)), a2((a - c).dot(e1), (a - c).dot(e2));
    const Eigen::Vector2d pa = a2 - p2;
    const double u = pa.squaredNorm() > 0 ? std::clamp(-p2.dot(pa) / pa.squaredNorm(), 0.0, 1.0) : 0.0;
    const bool clears = (p2 + u * pa).norm() >= radius * (1.0 - 1e-6);
    if (clears || sweep > std::numbers::pi) return {{p, a}};
    const double ap = (p - c).dot(z), aa = (a - c).dot(z);
    std::vector<Vec3> path{p};
    const int steps = std::max(1, static_cast<int>(std::ceil(sweep / kArcStep)));
    for (int k = 0; k <= steps; ++k) {
      const double f = static_cast<double>(k) / steps;
      const double ang = t_p + dir * f * sweep;
      path.push_back(c + (radius + lift) * (std::cos(ang) * e1 + std::sin(ang) * e2) +
                     (ap + f * (aa - ap)) * z);
    }
    path.push_back(a);
    return {path};
  }

  std::vector<std::vector<Vec3>> paths(1);
  const int wadr = d_->ten_wrapadr[tendon], wnum = d_->ten_wrapnum[tendon];
  for (int j = wadr; j < wadr + wnum; ++j) {
    const int obj = d_->wrap_obj[j];
    if (obj == -2) {  // a pulley splits the tendon
      if (!paths.back().empty()) paths.emplace_back();
      continue;
    }
    const Vec3 p = to_vec(d_->wrap_xpos + 3 * j);
    const bool pair = obj >= 0 && j + 1 < wadr + wnum && d_->wrap_obj[j + 1] == obj;
    if (!pair) {
      paths.back().push_back(p);
      continue;
    }
    const Vec3 q = to_vec(d_->wrap_xpos + 3 * (j + 1));
    const Vec3 c = to_vec(d_->geom_xpos + 3 * obj);
    const mjtNum* xm = d_->geom_xmat + 9 * obj;
    Vec3 axis(xm[2], xm[5], xm[8]);
    if (m_->geom_type[obj] != mjGEOM_CYLINDER) {
      axis = (p - c).cross(q - c);
      if (axis.norm() < 1e-12) axis = Vec3::UnitY();
      axis.normalize();
    }
    const double a0 = (p - c).dot(axis), a1 = (q - c).dot(axis);
    const Vec3 u0 = (p - c) - a0 * axis, u1 = (q - c) - a1 * axis;
    const double r0 = u0.norm(), r1 = u1.norm();
    if (r0 > 1e-12 && r1 > 1e-12) {
      const double angle = std::atan2(u0.cross(u1).dot(axis), u0.dot(u1));
      const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(angle) / kArcStep)));
      for (int s = 0; s <= steps; ++s) {
        const double f = static_cast<double>(s) / steps;
        const Vec3 dir = Eigen::AngleAxisd(f * angle, axis) * (u0 / r0);
        paths.back().push_back(c + (r0 + f * (r1 - r0) + lift) * dir + (a0 + f * (a1 - a0)) * axis);
      }
    } else {
      paths.back().push_back(p);
      paths.back().push_back(q);
    }
    ++j;  // q is done
  }
  return paths;
}

void AnkleScene::add_motor_arc(double signed_level) {
  const double level = clamp01(std::abs(signed_level));
  if (ids_.joint < 0 || level < 0.02) return;
  const Vec3 c = to_vec(d_->xanchor + 3 * ids_.joint);
  const Vec3 z = to_vec(d_->xaxis + 3 * ids_.joint).normalized();
  const int cam = camera_.fixedcamid;
  const Vec3 to_camera = to_vec(d_->cam_xpos + 3 * cam) - c;
  const Vec3 front = (to_camera.dot(z) >= 0.0 ? 1.0 : -1.0) * kMotorArcFront * z;
  Vec3 e1 = Vec3::UnitZ() - Vec3::UnitZ().dot(z) * z;
  if (e1.norm() < 1e-9) e1 = Vec3::UnitX();
  e1.normalize();
  const Vec3 e2 = z.cross(e1);
  const double dir = signed_level >= 0.0 ? 1.0 : -1.0;
  const double sweep = level * kMotorArcMax;
  const int steps = std::max(2, static_cast<int>(std::ceil(sweep / kArcStep)));
  auto point = [&](double ang) {
    return c + front + kMotorArcRadius * (std::cos(dir * ang) * e1 + std::sin(dir * ang) * e2);
  };
  const Rgba colour = motor_rgba(1.0);
  for (int k = 0; k < steps; ++k) {
    const Vec3 a = point(sweep * k / steps), b = point(sweep * (k + 1) / steps);
    mjvGeom* g = add_geom();
    if (g == nullptr) return;
    mjv_makeConnector(g, mjGEOM_CAPSULE, 0.012, a[0], a[1], a[2], b[0], b[1], b[2]);
    set_rgba(g, colour);
    g->emission = 0.4f;
  }
  // The arrow head, along the arc's tangent at its end.
  const Vec3 tip = point(sweep);
  const Vec3 tangent = dir * (-std::sin(dir * sweep) * e1 + std::cos(dir * sweep) * e2);
  const Vec3 head_end = tip + 0.06 * tangent;
  if (mjvGeom* g = add_geom()) {
    mjv_makeConnector(g, mjGEOM_ARROW, 0.02, tip[0], tip[1], tip[2], head_end[0], head_end[1],
                      head_end[2]);
    set_rgba(g, colour);
    g->emission = 0.4f;
  }
}

void AnkleScene::turn_target(double target_theta) {
  if (ids_.joint < 0 || !std::isfinite(target_theta)) return;
  const Vec3 anchor = to_vec(d_->xanchor + 3 * ids_.joint);
  const Vec3 axis = to_vec(d_->xaxis + 3 * ids_.joint);
  for (int i = 0; i < scene_.ngeom; ++i) {
    mjvGeom& g = scene_.geoms[i];
    if (g.objtype == mjOBJ_GEOM && g.objid == ids_.target && g.objid >= 0)
      turn_geom(&g, anchor, axis, target_theta);
  }
  // The MJCF marker sits behind the foot when the foot is on target; add a pointer
  // beyond the foot's tip, in front of the link, towards the target angle.
  const Mat3 rot = Eigen::AngleAxisd(target_theta, axis.normalized()).toRotationMatrix();
  const Vec3 down(0.0, 0.0, -1.0), front(0.0, -0.18, 0.0);
  const Vec3 a = anchor + front + rot * (0.76 * down), b = anchor + front + rot * (0.98 * down);
  if (mjvGeom* g = add_geom()) {
    mjv_makeConnector(g, mjGEOM_CAPSULE, 0.018, a[0], a[1], a[2], b[0], b[1], b[2]);
    set_rgba(g, {0.90f, 0.10f, 0.10f, 0.85f});
  }
}

void AnkleScene::add_ghosts(const std::vector<double>& ghost_thetas) {
  if (ghost_thetas.empty() || ids_.joint < 0) return;
  std::vector<double> thetas;
  const int n = static_cast<int>(ghost_thetas.size());
  if (n <= kMaxGhosts) {
    thetas = ghost_thetas;
  } else {
    for (int i = 0; i < kMaxGhosts; ++i)
      thetas.push_back(ghost_thetas[static_cast<std::size_t>(
          std::lround(static_cast<double>(i) * (n - 1) / (kMaxGhosts - 1)))]);
  }
  std::vector<mjvGeom> sources;
  for (int i = 0; i < scene_.ngeom; ++i) {
    const mjvGeom& g = scene_.geoms[i];
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && (g.objid == ids_.link || g.objid == ids_.foot))
      sources.push_back(g);
  }
  const Vec3 anchor = to_vec(d_->xanchor + 3 * ids_.joint);
  const Vec3 axis = to_vec(d_->xaxis + 3 * ids_.joint);
  for (double theta : thetas) {
    if (!std::isfinite(theta) || std::abs(theta - theta_) < kSameAngle) continue;
    for (const mjvGeom& src : sources) {
      mjvGeom* g = add_geom();
      if (g == nullptr) return;
      const int segid = g->segid;
      *g = src;
      g->objtype = mjOBJ_UNKNOWN;
      g->objid = -1;
      g->category = mjCAT_DECOR;
      g->segid = segid;
      g->emission = 0.2f;
      g->specular = 0.0f;
      set_rgba(g, ghost_rgba());
      turn_geom(g, anchor, axis, theta - theta_);
    }
  }
}

}  // namespace has
