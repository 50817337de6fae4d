#include "model/ankle_model.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <vector>

#include "model/actuator_callbacks.h"
#include "model/mjcf_layout.h"
#include "model/mujoco_messages.h"

#ifndef HAS_ASSET_DIR
#error "HAS_ASSET_DIR must name the assets/ folder"
#endif

namespace has {
namespace {

constexpr int kLinkJoint = 0;
const std::array<double, 3> kExpectedKinds = {mjcf::kKindValve, mjcf::kKindValve,
                                              mjcf::kKindMotor};

const mjtNum* dynprm(const mjModel* m, int id) { return m->actuator_dynprm + id * mjNDYN; }
const mjtNum* gainprm(const mjModel* m, int id) { return m->actuator_gainprm + id * mjNGAIN; }
const mjtNum* biasprm(const mjModel* m, int id) { return m->actuator_biasprm + id * mjNBIAS; }

// The link's geometry at theta = 0 in world coordinates, computed by MuJoCo itself.
struct LinkGeometry {
  double mass;
  double inertia;          // joint-space inertia qM at theta = 0
  double com_offset;       // distance from the axis to the centre of mass (s)
  double hang_alignment;   // cosine between the COM offset and gravity
  double axis_gravity_dot; // cosine between the axis and gravity
};

LinkGeometry link_geometry(const mjModel* m) {
  DataPtr d(mj_makeData(m));
  mj_resetData(m, d.get());
  mj_kinematics(m, d.get());
  mj_comPos(m, d.get());
  mj_crb(m, d.get());
  const int body = m->jnt_bodyid[kLinkJoint];
  const Eigen::Vector3d com = Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * body);
  const Eigen::Vector3d anchor = Eigen::Map<const Eigen::Vector3d>(d->xanchor + 3 * kLinkJoint);
  const Eigen::Vector3d axis = Eigen::Map<const Eigen::Vector3d>(d->xaxis + 3 * kLinkJoint);
  const Eigen::Vector3d gravity = Eigen::Map<const Eigen::Vector3d>(m->opt.gravity);
  Eigen::Vector3d offset = com - anchor;
  offset -= offset.dot(axis) * axis;
  const double g = gravity.norm();
  LinkGeometry geo{m->body_mass[body], d->qM[0], offset.norm(), 1.0, 0.0};
  if (g > 0.0 && geo.com_offset > 1e-12) geo.hang_alignment = offset.dot(gravity) / (geo.com_offset * g);
  if (g > 0.0) geo.axis_gravity_dot = axis.dot(gravity) / g;
  return geo;
}

std::string check_actuator(const mjModel* m, int id) {
  const std::string name = "actuator " + std::to_string(id) + " ";
  if (m->actuator_trntype[id] != mjTRN_JOINT || m->actuator_trnid[2 * id] != kLinkJoint)
    return name + "must act on the ankle joint";
  if (m->actuator_dyntype[id] != mjDYN_USER || m->actuator_gaintype[id] != mjGAIN_USER ||
      m->actuator_biastype[id] != mjBIAS_USER)
    return name + "must have dyntype, gaintype and biastype \"user\"";
  if (m->nuser_actuator < 1 || m->actuator_user[id * m->nuser_actuator] != kExpectedKinds[id])
    return name + "must declare its kind in user[0]: 1 for valve 1 and 2, 2 for the motor";
  if (!m->actuator_ctrllimited[id]) return name + "must be ctrllimited with a ctrlrange";
  const mjtNum lo = m->actuator_ctrlrange[2 * id], hi = m->actuator_ctrlrange[2 * id + 1];
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
    return name + "must have a finite ctrlrange with lower < upper";
  return {};
}

std::string check_structure(const mjModel* m) {
  if (m->nq != 1 || m->nv != 1 || m->njnt != 1 || m->jnt_type[kLinkJoint] != mjJNT_HINGE)
    return "the model must have exactly one joint, a hinge (the ankle)";
  if (m->nu != 3 || m->na != 3)
    return "the model must have exactly three actuators with activations: valve 1, valve 2, motor";
  for (int id = 0; id < m->nu; ++id) {
    std::string problem = check_actuator(m, id);
    if (!problem.empty()) return problem;
  }
  if (m->opt.integrator != mjINT_EULER) return "the model must use the Euler integrator";
  if (m->jnt_limited[kLinkJoint] || m->jnt_stiffness[kLinkJoint] != 0.0 ||
      m->dof_frictionloss[0] != 0.0)
    return "the ankle joint must have no limit, stiffness or friction loss (only damping mu)";
  if (m->neq != 0) return "the model must have no equality constraints";
  if (m->opt.density != 0.0 || m->opt.viscosity != 0.0)
    return "the model must have no medium density or viscosity";
  for (int t = 0; t < m->ntendon; ++t) {
    if (m->tendon_limited[t] || m->tendon_stiffness[t] != 0.0 || m->tendon_damping[t] != 0.0 ||
        m->tendon_frictionloss[t] != 0.0)
      return "tendons are for display only: no limits, stiffness, damping or friction loss";
  }
  const bool contacts_off = m->opt.disableflags & mjDSBL_CONTACT;
  for (int g = 0; g < m->ngeom && !contacts_off; ++g) {
    if (m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0)
      return "geoms must not collide (contype=\"0\" conaffinity=\"0\")";
  }
  return {};
}

std::string check_valves_and_motor(const mjModel* m) {
  for (int k = 0; k < mjNDYN; ++k)
    if (dynprm(m, kValve1)[k] != dynprm(m, kValve2)[k]) return "valve 1 and valve 2 must have the same dynprm";
  for (int k = 0; k < mjNGAIN; ++k)
    if (gainprm(m, kValve1)[k] != gainprm(m, kValve2)[k]) return "valve 1 and valve 2 must have the same gainprm";
  if (biasprm(m, kValve1)[mjcf::kBiasGamma] != biasprm(m, kValve2)[mjcf::kBiasGamma])
    return "valve 1 and valve 2 must have the same biasprm";
  const double r1 = m->actuator_gear[6 * kValve1], r2 = m->actuator_gear[6 * kValve2];
  if (!(r1 > 0.0) || r2 != -r1) return "valve gears must be +r (valve 1) and -r (valve 2), r > 0";
  if (m->actuator_gear[6 * kMotor] != 1.0) return "the motor gear must be 1";
  const double law = gainprm(m, kValve1)[mjcf::kGainSlackLaw];
  if (law != 0.0 && law != 1.0) return "valve gainprm[4] (slack law) must be 0 (hard) or 1 (smooth)";
  const mjtNum* range = m->actuator_forcerange + 2 * kMotor;
  if (m->actuator_forcelimited[kMotor] && range[0] != -range[1])
    return "the motor forcerange must be symmetric (it is the limit tau_m_max)";
  return {};
}

std::string check_geometry(const mjModel* m) {
  const LinkGeometry geo = link_geometry(m);
  if (m->body_subtreemass[m->jnt_bodyid[kLinkJoint]] != geo.mass)
    return "the link body must carry all moving mass (no child bodies with mass)";
  if (std::abs(geo.axis_gravity_dot) > 1e-9) return "the hinge axis must be horizontal";
  if (geo.com_offset > 0.0 && geo.hang_alignment < 1.0 - 1e-9)
    return "at theta = 0 the link's centre of mass must hang straight below the axis";
  return {};
}

}  // namespace

std::string default_model_path() { return std::string(HAS_ASSET_DIR) + "/ankle.xml"; }

std::string check_ankle_model(const mjModel* m) {
  if (!m) return "no model";
  for (auto check : {check_structure, check_valves_and_motor, check_geometry}) {
    std::string problem = check(m);
    if (!problem.empty()) return "not a hybrid ankle model: " + problem;
  }
  std::string problem = check_plant_parameters(read_plant_parameters(m));
  if (!problem.empty()) return "invalid plant parameter in the model: " + problem;
  return {};
}

ModelPtr load_ankle_model(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw ModelError("cannot load model " + path + ": no such file");
  install_mujoco_message_handlers();
  take_mujoco_warnings();  // only this load's count
  std::array<char, 1024> error{};
  ModelPtr m;
  try {
    m.reset(mj_loadXML(path.c_str(), nullptr, error.data(), error.size()));
  } catch (const ModelError& e) {
    throw ModelError("cannot load model " + path + ": " + e.what());
  }
  if (!m) throw ModelError("cannot load model " + path + ": " + error.data());
  if (const std::vector<std::string> warned = take_mujoco_warnings(); !warned.empty())
    throw ModelError("cannot use model " + path + ": MuJoCo warned while compiling it: " + warned.front());
  const std::string problem = check_ankle_model(m.get());
  if (!problem.empty()) throw ModelError("cannot use model " + path + ": " + problem);
  install_actuator_callbacks(m.get());
  return m;
}

PlantParameters read_plant_parameters(const mjModel* m) {
  PlantParameters p = read_valve_parameters(m, kValve1);
  const mjtNum* vdyn = dynprm(m, kValve1);
  p.Lp = vdyn[mjcf::kDynLp];
  p.Rp = vdyn[mjcf::kDynRp];
  p.r = m->actuator_gear[6 * kValve1];
  const mjtNum* mdyn = dynprm(m, kMotor);
  p.Lm = mdyn[mjcf::kDynLm];
  p.Rm = mdyn[mjcf::kDynRm];
  p.vc = mdyn[mjcf::kDynVc];
  p.ki = gainprm(m, kMotor)[mjcf::kGainKi];
  if (m->actuator_forcelimited[kMotor]) p.tau_m_max = m->actuator_forcerange[2 * kMotor + 1];
  const LinkGeometry geo = link_geometry(m);
  p.I = geo.inertia;
  p.m = geo.mass;
  p.s = geo.com_offset;
  p.mu = m->dof_damping[0];
  p.g = Eigen::Map<const Eigen::Vector3d>(m->opt.gravity).norm();
  return p;
}

void write_plant_parameters(const PlantParameters& p, mjModel* m) {
  const std::string problem = check_plant_parameters(p);
  if (!problem.empty()) throw ModelError(problem);
  if (p.slack == SlackLaw::kGiven) {
    throw ModelError("the given slack law (a fixed mode) has no MJCF form: use hard or smooth");
  }
  for (int id : {kValve1, kValve2}) {
    mjtNum* dyn = m->actuator_dynprm + id * mjNDYN;
    mjtNum* gain = m->actuator_gainprm + id * mjNGAIN;
    dyn[mjcf::kDynLp] = p.Lp;
    dyn[mjcf::kDynRp] = p.Rp;
    gain[mjcf::kGainAlpha] = p.alpha;
    gain[mjcf::kGainBeta] = p.beta;
    gain[mjcf::kGainKeps] = p.keps;
    gain[mjcf::kGainL0] = p.L0;
    gain[mjcf::kGainSlackLaw] = p.slack == SlackLaw::kSmooth ? 1.0 : 0.0;
    gain[mjcf::kGainSlackWidth] = p.slack_width;
    m->actuator_biasprm[id * mjNBIAS + mjcf::kBiasGamma] = p.gamma;
    m->actuator_gear[6 * id] = id == kValve1 ? p.r : -p.r;
  }
  mjtNum* mdyn = m->actuator_dynprm + kMotor * mjNDYN;
  mdyn[mjcf::kDynLm] = p.Lm;
  mdyn[mjcf::kDynRm] = p.Rm;
  mdyn[mjcf::kDynVc] = p.vc;
  m->actuator_gainprm[kMotor * mjNGAIN + mjcf::kGainKi] = p.ki;
  m->actuator_forcelimited[kMotor] = std::isfinite(p.tau_m_max);
  if (std::isfinite(p.tau_m_max)) {
    m->actuator_forcerange[2 * kMotor] = -p.tau_m_max;
    m->actuator_forcerange[2 * kMotor + 1] = p.tau_m_max;
  }
  m->dof_damping[0] = p.mu;
  Eigen::Map<Eigen::Vector3d> gravity(m->opt.gravity);
  gravity = gravity.norm() > 0.0 ? Eigen::Vector3d(gravity.normalized() * p.g)
                                 : Eigen::Vector3d(0.0, 0.0, -p.g);
  // Inertia: keep the COM direction, set its distance s; make the body's own inertia
  // isotropic so that I = I_com + m s^2 + armature holds about the hinge axis.
  const int body = m->jnt_bodyid[kLinkJoint];
  Eigen::Map<Eigen::Vector3d> ipos(m->body_ipos + 3 * body);
  const Eigen::Vector3d joint_pos = Eigen::Map<const Eigen::Vector3d>(m->jnt_pos + 3 * kLinkJoint);
  const Eigen::Vector3d offset = ipos - joint_pos;
  const Eigen::Vector3d direction = offset.norm() > 1e-12 ? offset.normalized() : Eigen::Vector3d(0, 0, -1);
  ipos = joint_pos + p.s * direction;
  const double own_inertia = p.I - p.m * p.s * p.s - m->dof_armature[0];
  if (!(own_inertia > 0.0)) throw ModelError("parameter I must exceed m s^2 (plus armature)");
  m->body_mass[body] = p.m;
  for (int k = 0; k < 3; ++k) m->body_inertia[3 * body + k] = own_inertia;
  DataPtr d(mj_makeData(m));
  mj_setConst(m, d.get());
}

ControlBounds read_control_bounds(const mjModel* m) {
  ControlBounds bounds;
  for (int k = 0; k < kControlDim; ++k) {
    bounds.lower[k] = m->actuator_ctrlrange[2 * k];
    bounds.upper[k] = m->actuator_ctrlrange[2 * k + 1];
  }
  return bounds;
}

State read_state(const mjModel* m, const mjData* d) {
  State x;
  x[kTheta] = d->qpos[0];
  x[kOmega] = d->qvel[0];
  for (int k = 0; k < m->na; ++k) x[kP1 + k] = d->act[k];
  return x;
}

void write_state(const mjModel* m, const State& x, mjData* d) {
  d->qpos[0] = x[kTheta];
  d->qvel[0] = x[kOmega];
  for (int k = 0; k < m->na; ++k) d->act[k] = x[kP1 + k];
}

}  // namespace has
