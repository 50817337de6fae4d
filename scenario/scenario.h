// The scenario: everything a planning run needs besides the plant parameters (which
// live in the MJCF). `hybrid-studio plan SCENARIO.json` reads one and the studio saves
// its settings as one; scenario/scenario_json.h reads and writes the file.
#pragma once

#include <string>
#include <string_view>

#include "model/actuator_set.h"
#include "model/plant_parameters.h"
#include "model/plant_types.h"
#include "model/reference_dynamics.h"
#include "scenario/reference.h"
#include "scenario/run_settings.h"

namespace has {

// Which dynamics the planner differentiates and rolls out.
enum class Backend {
  kAnalytic,  // the Eigen reference model (model/reference_dynamics.h)
  kMujoco,    // mj_step on the MJCF, finite-difference Jacobians
};
std::string_view to_string(Backend backend);  // the file names: "analytic", "mujoco"

// The paper's initial states (Sec. IV-B): Case 1 and Case 2.
inline const State kPaperCase1X0 = (State() << -0.7, 0.0, 0.0, 0.0, 0.0).finished();
inline const State kPaperCase2X0 = (State() << -1.0, 1.7, 0.0, 0.0, 0.0).finished();

// Terminal weight diagonal: angle and velocity only; pressures and current are free.
inline const State kDefaultWx = (State() << 100.0, 20.0, 0.0, 0.0, 0.0).finished();

// The control weight as printed in the paper, in our order (vv1, vv2, vm): it puts
// 1e-4 on the first valve, which contradicts the text (the cheap actuator is the
// motor), so the paper's labels look swapped.
inline const Control kPaperWuAsPrinted = Control(0.0001, 0.1, 0.1);

// The default control weight (vv1, vv2, vm): the swapped reading, 1e-4 on the motor.
// Provisional: which order reproduces Table III is still being measured. This is the
// one place to change it; assets/scenarios/case*.json spell it out and must be
// rewritten with it (tests/scenario checks they equal paper_case()).
inline const Control kDefaultWu = Control(0.1, 0.1, 0.0001);

struct Scenario {
  std::string name;             // free label for plots and logs; "" = none
  std::string model;            // MJCF path; "" = the shipped assets/ankle.xml
  State x0 = kPaperCase1X0;     // initial state [theta, omega, P1, P2, i]
  State x_des = State::Zero();  // target state of the terminal cost
  State Wx = kDefaultWx;        // diagonal of the terminal weight, >= 0
  Control Wu = kDefaultWu;      // diagonal of the control weight (vv1, vv2, vm), >= 0
  // Tracking: the running state weight's diagonal (0: eq. 19 as printed) and the
  // reference it pulls towards at every knot (constant: x_des).
  State Wx_run = State::Zero();
  Reference reference;
  double horizon_s = 1.5;       // T in seconds; a whole multiple of dt
  double dt = 0.01;             // control and integration step in seconds
  ActuatorSet actuators = ActuatorSet::kHybrid;
  SlackLaw slack = SlackLaw::kHard;
  Backend backend = Backend::kAnalytic;
  // The analytic back-end may use either scheme; the MuJoCo back-end integrates with
  // MuJoCo's own, so it needs kMujocoEuler (the parser sets it when "scheme" is absent).
  DiscreteScheme scheme = DiscreteScheme::kExplicitEuler;
  // How record, screenshot and the studio run the plan (keys run_mode, duration_s,
  // replan_every, disturbance, plant, width, height, fps, time_s).
  RunSettings run;

  int horizon_steps() const;  // round(horizon_s / dt)
};

// The paper's scenarios, `which` = 1 or 2 (else std::invalid_argument): the defaults
// with x0 of Case 1 or Case 2, named "case1" or "case2".
Scenario paper_case(int which);

// Empty when the scenario is one a planner can run and the parser would accept;
// otherwise a message starting with the offending field, e.g. `field "dt": ...`.
std::string check_scenario(const Scenario& s);

// A tracking task: a running state weight or a reference that is not constant.
bool is_tracking(const Scenario& s);

// Every field equal, doubles bit for bit (so -0.0 differs from 0.0): what a file
// round trip must preserve.
bool same_scenario(const Scenario& a, const Scenario& b);

}  // namespace has
