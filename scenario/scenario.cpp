#include "scenario/scenario.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace has {
namespace {

// Physical ranges of the task (docs/user-guide.md lists them). dt: below 0.1 ms the
// plan is longer than anything this tool is for, above 0.1 s a step is ten of the
// motor's time constants Lm/Rm (Table I). The horizon: the paper's is 1.5 s; 10 s is
// 1000 steps at its dt, well past where a plan takes minutes, and at least one step.
constexpr double kMinDt = 1e-4, kMaxDt = 0.1;
constexpr double kMaxHorizon = 10.0;
constexpr double kStepTolerance = 1e-9;  // relative, on horizon_s
// Angles: the hinge has no range in the MJCF (a full turn of the pulley), so a state
// is one turn either side of hanging; speeds up to 100 rad/s, twenty times Case 2's
// worst (-1.0 rad, 1.7 rad/s) and far beyond what the 1 N m motor reaches.
constexpr double kMaxAngle = 3.141592653589793, kMaxSpeed = 100.0;
constexpr std::size_t kMaxNameBytes = 256, kMaxPathBytes = 4096;

// Shortest text that reads back as the same double, in %g style (200000, not 2e+05).
std::string number(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value, std::chars_format::general).ptr;
  return std::string(text, end);
}

std::string field(const char* name) { return std::string("field \"") + name + "\": "; }

template <int N>
std::string check_finite(const char* name, const Eigen::Matrix<double, N, 1>& v) {
  for (int k = 0; k < N; ++k) {
    if (!std::isfinite(v[k])) {
      return field(name) + "element " + std::to_string(k) + " is not finite";
    }
  }
  return {};
}

template <int N>
std::string check_weights(const char* name, const Eigen::Matrix<double, N, 1>& w) {
  for (int k = 0; k < N; ++k) {
    if (w[k] < 0.0) {
      return field(name) + "weights must be >= 0, element " + std::to_string(k) + " is " +
             number(w[k]);
    }
  }
  return {};
}

std::string check_numbers_finite(const Scenario& s) {
  for (auto problem : {check_finite("x0", s.x0), check_finite("x_des", s.x_des),
                       check_finite("Wx", s.Wx), check_finite("Wu", s.Wu),
                       check_finite("Wx_run", s.Wx_run)}) {
    if (!problem.empty()) return problem;
  }
  if (!std::isfinite(s.horizon_s)) return field("horizon_s") + "is not finite";
  if (!std::isfinite(s.dt)) return field("dt") + "is not finite";
  return {};
}

std::string check_horizon(double horizon_s, double dt) {
  if (!(dt >= kMinDt && dt <= kMaxDt))
    return field("dt") + "must be in [" + number(kMinDt) + ", " + number(kMaxDt) + "] s, got " + number(dt);
  if (!(horizon_s >= dt * (1.0 - kStepTolerance) && horizon_s <= kMaxHorizon))
    return field("horizon_s") + "must be in [dt, " + number(kMaxHorizon) + "] s = [" + number(dt) +
           ", " + number(kMaxHorizon) + "], got " + number(horizon_s);
  const double steps = horizon_s / dt;
  if (std::abs(horizon_s - std::round(steps) * dt) > kStepTolerance * horizon_s) {
    return field("horizon_s") + number(horizon_s) +
           " is not a whole multiple of dt = " + number(dt) + " (within 1e-9 relative)";
  }
  return {};
}

// The valves only fill (vv >= 0) and the pressure decays towards 0 (eq. 1), so the
// plant can never reach a negative pressure, and eq. (2) means nothing there. The
// upper bounds of the pressures and the current depend on the model's parameters and
// ctrlrange: app/planning.h checks them where scenario and model meet.
std::string check_state(const char* name, const State& x) {
  for (int k : {kP1, kP2}) {
    if (x[k] < 0.0) {
      return field(name) + "negative pressure P" + std::to_string(k - kP1 + 1) + " = " +
             number(x[k]) + " is unphysical (P1, P2 must be >= 0)";
    }
  }
  if (std::abs(x[kTheta]) > kMaxAngle)
    return field(name) + "angle theta = " + number(x[kTheta]) + " rad is outside [-pi, pi]";
  if (std::abs(x[kOmega]) > kMaxSpeed)
    return field(name) + "speed omega = " + number(x[kOmega]) + " rad/s is outside [-" +
           number(kMaxSpeed) + ", " + number(kMaxSpeed) + "]";
  return {};
}

// A control weight of zero on every enabled actuator makes the cost blind to effort:
// the plan is free to use any control and the minimum-energy problem is degenerate.
std::string check_effort_weighted(const Control& Wu, ActuatorSet set) {
  for (int k = 0; k < kControlDim; ++k) {
    if (control_enabled(set, k) && Wu[k] > 0.0) return {};
  }
  return field("Wu") + "at least one enabled actuator (actuators \"" +
         std::string(to_string(set)) + "\") needs a positive control weight";
}

std::string check_text_lengths(const Scenario& s) {
  if (s.name.size() > kMaxNameBytes)
    return field("name") + "is " + std::to_string(s.name.size()) + " bytes long; at most " +
           std::to_string(kMaxNameBytes) + " are allowed";
  if (s.model.size() > kMaxPathBytes)
    return field("model") + "is " + std::to_string(s.model.size()) + " bytes long; at most " +
           std::to_string(kMaxPathBytes) + " are allowed";
  return {};
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

template <int N>
bool same_bits(const Eigen::Matrix<double, N, 1>& a, const Eigen::Matrix<double, N, 1>& b) {
  for (int k = 0; k < N; ++k) {
    if (!same_bits(a[k], b[k])) return false;
  }
  return true;
}

}  // namespace

std::string_view to_string(Backend backend) {
  return backend == Backend::kAnalytic ? "analytic" : "mujoco";
}

int Scenario::horizon_steps() const { return static_cast<int>(std::lround(horizon_s / dt)); }

Scenario paper_case(int which) {
  if (which != 1 && which != 2) {
    throw std::invalid_argument("paper_case: the paper has cases 1 and 2, not " +
                                std::to_string(which));
  }
  Scenario s;
  s.name = which == 1 ? "case1" : "case2";
  s.x0 = which == 1 ? kPaperCase1X0 : kPaperCase2X0;
  return s;
}

std::string check_scenario(const Scenario& s) {
  for (auto problem :
       {check_text_lengths(s), check_numbers_finite(s), check_weights("Wx", s.Wx),
        check_weights("Wu", s.Wu), check_weights("Wx_run", s.Wx_run),
        check_effort_weighted(s.Wu, s.actuators), check_horizon(s.horizon_s, s.dt),
        check_state("x0", s.x0), check_state("x_des", s.x_des)}) {
    if (!problem.empty()) return problem;
  }
  if (std::string problem = check_reference(s.reference, s.horizon_s, s.dt); !problem.empty()) return problem;
  if (std::string problem = check_run_settings(s.run); !problem.empty()) return problem;
  if (s.backend == Backend::kMujoco && s.scheme != DiscreteScheme::kMujocoEuler) {
    return field("scheme") + "\"" + std::string(to_string(s.scheme)) +
           "\" is not possible with backend \"mujoco\": MuJoCo integrates with its own "
           "scheme; use \"mujoco\"";
  }
  return {};
}

bool is_tracking(const Scenario& s) {
  return (s.Wx_run.array() != 0.0).any() || s.reference.kind != ReferenceKind::kConstant;
}

bool same_scenario(const Scenario& a, const Scenario& b) {
  return a.name == b.name && a.model == b.model && same_bits(a.x0, b.x0) &&
         same_bits(a.x_des, b.x_des) && same_bits(a.Wx, b.Wx) && same_bits(a.Wu, b.Wu) &&
         same_bits(a.horizon_s, b.horizon_s) && same_bits(a.dt, b.dt) &&
         a.actuators == b.actuators && a.slack == b.slack && a.backend == b.backend &&
         a.scheme == b.scheme && same_bits(a.Wx_run, b.Wx_run) &&
         same_reference(a.reference, b.reference) && same_run_settings(a.run, b.run);
}

}  // namespace has
