#include "model/actuator_callbacks.h"

#include <algorithm>
#include <mutex>

#include "model/ankle_model.h"
#include "model/mjcf_layout.h"
#include "model/muscle.h"

namespace has {
namespace {

double actuator_kind(const mjModel* m, int id) {
  return m->nuser_actuator > 0 ? m->actuator_user[id * m->nuser_actuator] : 0.0;
}

// MuJoCo stores activations only for the last na actuators.
mjtNum activation(const mjModel* m, const mjData* d, int id) {
  return d->act[id - (m->nu - m->na)];
}

mjtNum control(const mjModel* m, const mjData* d, int id) {
  const mjtNum u = d->ctrl[id];
  if (!m->actuator_ctrllimited[id]) return u;
  return std::clamp(u, m->actuator_ctrlrange[2 * id], m->actuator_ctrlrange[2 * id + 1]);
}

}  // namespace

PlantParameters read_valve_parameters(const mjModel* m, int id) {
  const mjtNum* gain = m->actuator_gainprm + id * mjNGAIN;
  PlantParameters p;
  p.alpha = gain[mjcf::kGainAlpha];
  p.beta = gain[mjcf::kGainBeta];
  p.keps = gain[mjcf::kGainKeps];
  p.L0 = gain[mjcf::kGainL0];
  p.slack = gain[mjcf::kGainSlackLaw] != 0.0 ? SlackLaw::kSmooth : SlackLaw::kHard;
  p.slack_width = gain[mjcf::kGainSlackWidth];
  p.gamma = m->actuator_biasprm[id * mjNBIAS + mjcf::kBiasGamma];
  return p;
}

mjtNum ankle_actuator_dynamics(const mjModel* m, const mjData* d, int id) {
  const mjtNum* dyn = m->actuator_dynprm + id * mjNDYN;
  const mjtNum a = activation(m, d, id);
  const mjtNum u = control(m, d, id);
  const double kind = actuator_kind(m, id);
  if (kind == mjcf::kKindValve) {  // eq. (1): Lp dP/dt = -Rp P + vv
    return (-dyn[mjcf::kDynRp] * a + u) / dyn[mjcf::kDynLp];
  }
  if (kind == mjcf::kKindMotor) {  // eq. (4): Lm di/dt = -Rm i + vc + vm
    return (-dyn[mjcf::kDynRm] * a + dyn[mjcf::kDynVc] + u) / dyn[mjcf::kDynLm];
  }
  return 0.0;
}

// Eq. (2) is F = h (alpha (1 - eps)^2 + beta) P + h gamma: the P-proportional part is
// the gain (MuJoCo multiplies it by the activation P), the rest the bias.
mjtNum ankle_actuator_gain(const mjModel* m, const mjData* d, int id) {
  const double kind = actuator_kind(m, id);
  if (kind == mjcf::kKindMotor) return m->actuator_gainprm[id * mjNGAIN + mjcf::kGainKi];
  if (kind != mjcf::kKindValve) return 0.0;
  const PlantParameters p = read_valve_parameters(m, id);
  const double pressure = activation(m, d, id);
  const double h =
      slack_flag(p.slack, p.slack_width, string_margin(p, pressure, d->actuator_length[id])).h;
  const double contraction = 1.0 - p.keps * pressure;
  return h * (p.alpha * contraction * contraction + p.beta);
}

mjtNum ankle_actuator_bias(const mjModel* m, const mjData* d, int id) {
  if (actuator_kind(m, id) != mjcf::kKindValve) return 0.0;
  const PlantParameters p = read_valve_parameters(m, id);
  const double margin = string_margin(p, activation(m, d, id), d->actuator_length[id]);
  return slack_flag(p.slack, p.slack_width, margin).h * p.gamma;
}

void install_actuator_callbacks(const mjModel* m) {
  const std::string problem = check_ankle_model(m);
  if (!problem.empty()) throw ModelError(problem);
  // The pointers are process-wide: set them once, so that threads loading models
  // concurrently never write them while another thread's mj_step reads them.
  static std::once_flag installed;
  std::call_once(installed, [] {
    mjcb_act_dyn = ankle_actuator_dynamics;
    mjcb_act_gain = ankle_actuator_gain;
    mjcb_act_bias = ankle_actuator_bias;
  });
}

}  // namespace has
