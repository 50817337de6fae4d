// Shared fixtures of the engine tests: the paper's reaching problem (Sec. IV-A,
// Table II) for both initial states and the three actuator sets, the ankle model
// loaded once, and the analytic back-end on its parameters.
#pragma once

#include <string>
#include <vector>

#include "ankle/analytic_dynamics.h"
#include "ankle/problem.h"
#include "ankle/trajectory.h"
#include "model/actuator_set.h"
#include "model/ankle_model.h"
#include "model/plant_types.h"

namespace has::test {

// The two initial states of the paper.
inline const State kCase1 = State(-0.7, 0.0, 0.0, 0.0, 0.0);  // near, at rest
inline const State kCase2 = State(-1.0, 1.7, 0.0, 0.0, 0.0);  // far, fast

// Wu in the order (vv1, vv2, vm): our default, and the paper's print order.
inline const Control kDefaultWu = Control(0.1, 0.1, 0.0001);
inline const Control kPrintedWu = Control(0.0001, 0.1, 0.1);

inline constexpr double kDt = 0.01;
inline constexpr int kHorizon = 150;

inline const std::vector<ActuatorSet> kAllSets = {ActuatorSet::kHybrid, ActuatorSet::kMotorOnly,
                                                  ActuatorSet::kPneumaticOnly};

inline OptimalControlProblem paper_problem(const State& x0, ActuatorSet set,
                                           const Control& Wu = kDefaultWu) {
  OptimalControlProblem p;
  p.x0 = x0;
  p.horizon = kHorizon;
  p.cost.x_des = State::Zero();
  p.cost.Wx = State(100.0, 20.0, 0.0, 0.0, 0.0);
  p.cost.Wu = Wu;
  p.cost.dt = kDt;
  p.bounds = ControlBounds{};
  p.actuators = set;
  return p;
}

// assets/ankle.xml, loaded once per test executable (read-only afterwards).
inline const mjModel* ankle_model() {
  static const ModelPtr model = load_ankle_model(default_model_path());
  return model.get();
}

inline PlantParameters nominal_parameters() { return read_plant_parameters(ankle_model()); }

// The planner's default back-end: the analytic model with the paper's explicit Euler.
inline AnalyticDynamics analytic_dynamics(SlackLaw law, double width,
                                          DiscreteScheme scheme = DiscreteScheme::kExplicitEuler,
                                          PlantParameters params = nominal_parameters()) {
  params.slack = law;
  params.slack_width = width;
  return AnalyticDynamics(params, scheme, kDt);
}

inline std::vector<Control> zero_controls(int horizon = kHorizon) {
  return std::vector<Control>(horizon, Control::Zero());
}

// Table III's measures: Ua = sum vv1^2 + vv2^2, Um = sum vm^2 over the controls.
inline double pneumatic_usage(const std::vector<Control>& controls) {
  double sum = 0.0;
  for (const Control& u : controls) sum += u[kValve1] * u[kValve1] + u[kValve2] * u[kValve2];
  return sum;
}
inline double motor_usage(const std::vector<Control>& controls) {
  double sum = 0.0;
  for (const Control& u : controls) sum += u[kMotor] * u[kMotor];
  return sum;
}

inline std::string case_name(const State& x0) { return x0 == kCase1 ? "case1" : "case2"; }
inline std::string label(const State& x0, ActuatorSet set) {
  return case_name(x0) + "/" + std::string(to_string(set));
}

}  // namespace has::test
