#include "model/reference_dynamics.h"

#include <cmath>

#include "model/muscle.h"

namespace has {
namespace {

// The joint torque tau = tau_a + tau_m (eqs. 3, 5, 7) and its gradient in x.
struct TorqueTerms {
  double tau;
  Eigen::Matrix<double, 1, kStateDim> dtau_dx;
  JointTorques parts;
};

// Eq. (5) with the optional limit: ki i, or +-tau_m_max past it.
double motor_torque(const PlantParameters& p, double current, bool* saturated) {
  const double raw = p.ki * current;
  *saturated = std::abs(raw) > p.tau_m_max;
  return *saturated ? std::copysign(p.tau_m_max, raw) : raw;
}

TorqueTerms torque_terms(const PlantParameters& p, const State& x) {
  // Muscle 1 wraps the side whose string lengthens with +theta, muscle 2 the other.
  const MuscleForce f1 = muscle_force(p, 0, x[kP1], p.r * x[kTheta]);
  const MuscleForce f2 = muscle_force(p, 1, x[kP2], -p.r * x[kTheta]);
  bool motor_saturated = false;
  const double tau_m = motor_torque(p, x[kCurrent], &motor_saturated);

  TorqueTerms t;
  t.parts = {p.r * (f1.force - f2.force), tau_m, f1.h, f2.h};
  t.tau = t.parts.tau_a + t.parts.tau_m;
  t.dtau_dx.setZero();
  t.dtau_dx[kTheta] = p.r * (f1.dforce_dlength * p.r - f2.dforce_dlength * (-p.r));
  t.dtau_dx[kP1] = p.r * f1.dforce_dP;
  t.dtau_dx[kP2] = -p.r * f2.dforce_dP;
  t.dtau_dx[kCurrent] = motor_saturated ? 0.0 : p.ki;
  return t;
}

// torque_terms(p, x).tau alone, to the bit: the rollout's step needs no gradient.
double joint_torque(const PlantParameters& p, const State& x) {
  const double f1 = muscle_tension(p, 0, x[kP1], p.r * x[kTheta]);
  const double f2 = muscle_tension(p, 1, x[kP2], -p.r * x[kTheta]);
  bool motor_saturated = false;
  return p.r * (f1 - f2) + motor_torque(p, x[kCurrent], &motor_saturated);
}

// The activation rates of eqs. (1) and (4): rows P1, P2, i of f.
void activation_rates(const PlantParameters& p, const State& x, const Control& u, State* f,
                      StateMatrix* fx, ControlMatrix* fu) {
  (*f)[kP1] = (-p.Rp * x[kP1] + u[kValve1]) / p.Lp;
  (*f)[kP2] = (-p.Rp * x[kP2] + u[kValve2]) / p.Lp;
  (*f)[kCurrent] = (-p.Rm * x[kCurrent] + p.vc + u[kMotor]) / p.Lm;
  if (fx) {
    (*fx)(kP1, kP1) = -p.Rp / p.Lp;
    (*fx)(kP2, kP2) = -p.Rp / p.Lp;
    (*fx)(kCurrent, kCurrent) = -p.Rm / p.Lm;
  }
  if (fu) {
    (*fu)(kP1, kValve1) = 1.0 / p.Lp;
    (*fu)(kP2, kValve2) = 1.0 / p.Lp;
    (*fu)(kCurrent, kMotor) = 1.0 / p.Lm;
  }
}

double gravity_torque(const PlantParameters& p, double theta) {
  return p.m * p.g * p.s * std::sin(theta);
}

State mujoco_euler_step(const PlantParameters& p, double dt, const State& x, const Control& u,
                        StateMatrix* A, ControlMatrix* B) {
  State rates = State::Zero();
  StateMatrix fx = StateMatrix::Zero();
  ControlMatrix fu = ControlMatrix::Zero();
  activation_rates(p, x, u, &rates, &fx, &fu);
  const bool need_jacobians = A || B;
  const TorqueTerms t = need_jacobians ? torque_terms(p, x) : TorqueTerms{joint_torque(p, x), Eigen::Matrix<double, 1, kStateDim>::Zero(), {}};
  const double inertia = p.I + dt * p.mu;  // implicit damping
  const double accel = (t.tau - p.mu * x[kOmega] - gravity_torque(p, x[kTheta])) / inertia;

  State next = x + dt * rates;
  next[kOmega] = x[kOmega] + dt * accel;
  next[kTheta] = x[kTheta] + dt * next[kOmega];
  if (need_jacobians) {
    Eigen::Matrix<double, 1, kStateDim> daccel = t.dtau_dx / inertia;
    daccel[kTheta] -= p.m * p.g * p.s * std::cos(x[kTheta]) / inertia;
    daccel[kOmega] -= p.mu / inertia;
    StateMatrix a = StateMatrix::Identity() + dt * fx;
    a.row(kOmega) = StateMatrix::Identity().row(kOmega) + dt * daccel;
    a.row(kTheta) = StateMatrix::Identity().row(kTheta) + dt * a.row(kOmega);
    if (A) *A = a;
    // u reaches omega and theta only through the activations, one step later.
    if (B) *B = dt * fu;
  }
  return next;
}

}  // namespace

std::string_view to_string(DiscreteScheme scheme) {
  return scheme == DiscreteScheme::kExplicitEuler ? "euler" : "mujoco";
}

std::optional<DiscreteScheme> scheme_from_string(std::string_view name) {
  if (name == "euler") return DiscreteScheme::kExplicitEuler;
  if (name == "mujoco") return DiscreteScheme::kMujocoEuler;
  return std::nullopt;
}

JointTorques joint_torques(const PlantParameters& p, const State& x) {
  return torque_terms(p, x).parts;
}

State continuous_dynamics(const PlantParameters& p, const State& x, const Control& u,
                          StateMatrix* fx, ControlMatrix* fu) {
  State f = State::Zero();
  if (fx) fx->setZero();
  if (fu) fu->setZero();
  activation_rates(p, x, u, &f, fx, fu);
  // Eq. (6): I theta'' = -mu theta' - m g s sin(theta) + tau.
  f[kTheta] = x[kOmega];
  if (!fx) {
    f[kOmega] = (joint_torque(p, x) - p.mu * x[kOmega] - gravity_torque(p, x[kTheta])) / p.I;
    return f;
  }
  const TorqueTerms t = torque_terms(p, x);
  f[kOmega] = (t.tau - p.mu * x[kOmega] - gravity_torque(p, x[kTheta])) / p.I;
  (*fx)(kTheta, kOmega) = 1.0;
  fx->row(kOmega) = t.dtau_dx / p.I;
  (*fx)(kOmega, kTheta) -= p.m * p.g * p.s * std::cos(x[kTheta]) / p.I;
  (*fx)(kOmega, kOmega) -= p.mu / p.I;
  return f;
}

State discrete_step(const PlantParameters& p, DiscreteScheme scheme, double dt, const State& x,
                    const Control& u, StateMatrix* A, ControlMatrix* B) {
  if (scheme == DiscreteScheme::kMujocoEuler) return mujoco_euler_step(p, dt, x, u, A, B);
  // Eq. (11) and its linearisation, eqs. (12) and (13).
  StateMatrix fx;
  ControlMatrix fu;
  const bool need_jacobians = A || B;
  const State f = continuous_dynamics(p, x, u, need_jacobians ? &fx : nullptr,
                                      need_jacobians ? &fu : nullptr);
  if (A) *A = StateMatrix::Identity() + dt * fx;
  if (B) *B = dt * fu;
  return x + dt * f;
}

}  // namespace has
