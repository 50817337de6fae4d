#include "scenario/scenario.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace has {
namespace {

// Far beyond any plan this tool makes (the paper's has 150 steps): a longer one is
// almost certainly a typo in dt or horizon_s, better reported than planned.
constexpr double kMaxSteps = 100000;
constexpr double kStepTolerance = 1e-9;  // relative, on horizon_s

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
                       check_finite("Wx", s.Wx), check_finite("Wu", s.Wu)}) {
    if (!problem.empty()) return problem;
  }
  if (!std::isfinite(s.horizon_s)) return field("horizon_s") + "is not finite";
  if (!std::isfinite(s.dt)) return field("dt") + "is not finite";
  return {};
}

std::string check_horizon(double horizon_s, double dt) {
  if (!(horizon_s > 0.0)) return field("horizon_s") + "must be > 0, got " + number(horizon_s);
  if (!(dt > 0.0)) return field("dt") + "must be > 0, got " + number(dt);
  const double steps = horizon_s / dt;
  if (steps > kMaxSteps + 0.5) {
    return field("horizon_s") + number(horizon_s) + " s at dt = " + number(dt) + " is " +
           number(std::round(steps)) + " steps; at most " + number(kMaxSteps) + " are allowed";
  }
  if (std::abs(horizon_s - std::round(steps) * dt) > kStepTolerance * horizon_s) {
    return field("horizon_s") + number(horizon_s) +
           " is not a whole multiple of dt = " + number(dt) + " (within 1e-9 relative)";
  }
  return {};
}

// The valves only fill (vv >= 0) and the pressure decays towards 0 (eq. 1), so the
// plant can never reach a negative pressure, and eq. (2) means nothing there.
std::string check_pressures(const State& x0) {
  for (int k : {kP1, kP2}) {
    if (x0[k] < 0.0) {
      return field("x0") + "negative pressure P" + std::to_string(k - kP1 + 1) + " = " +
             number(x0[k]) + " is unphysical (P1, P2 must be >= 0)";
    }
  }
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
       {check_numbers_finite(s), check_weights("Wx", s.Wx), check_weights("Wu", s.Wu),
        check_horizon(s.horizon_s, s.dt), check_pressures(s.x0)}) {
    if (!problem.empty()) return problem;
  }
  if (std::string problem = check_run_settings(s.run); !problem.empty()) return problem;
  if (s.backend == Backend::kMujoco && s.scheme != DiscreteScheme::kMujocoEuler) {
    return field("scheme") + "\"" + std::string(to_string(s.scheme)) +
           "\" is not possible with backend \"mujoco\": MuJoCo integrates with its own "
           "scheme; use \"mujoco\"";
  }
  return {};
}

bool same_scenario(const Scenario& a, const Scenario& b) {
  return a.name == b.name && a.model == b.model && same_bits(a.x0, b.x0) &&
         same_bits(a.x_des, b.x_des) && same_bits(a.Wx, b.Wx) && same_bits(a.Wu, b.Wu) &&
         same_bits(a.horizon_s, b.horizon_s) && same_bits(a.dt, b.dt) &&
         a.actuators == b.actuators && a.slack == b.slack && a.backend == b.backend &&
         a.scheme == b.scheme && same_run_settings(a.run, b.run);
}

}  // namespace has
