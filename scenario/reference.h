// The reference a tracking task follows: the joint angle theta(t) and velocity
// omega(t) over the horizon (scenario key "reference"). The pressures and the current
// of the reference are those of x_des. Kinds:
//   constant: x_des at every knot (point-to-point, the paper's task; the default);
//   sine:     theta = offset + amplitude sin(2 pi f t);
//   chirp:    theta = amplitude sin(phi(t)), the frequency sweeping linearly from f0 at
//             t = 0 to f1 at the end of the horizon, phi = 2 pi (f0 t + (f1 - f0) t^2 / (2 T));
//   csv:      samples t,theta[,omega] read from a file, linear between them.
// omega is d theta / dt: exact for sine and chirp, and for a CSV without an omega
// column the differences of theta (central inside, one-sided at the ends).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "model/plant_types.h"

namespace has {

enum class ReferenceKind { kConstant, kSine, kChirp, kCsv };
std::string_view to_string(ReferenceKind kind);  // the file names: "constant", ...

struct ReferenceSamples {
  std::vector<double> t, theta, omega;  // omega from the file, or from theta's differences
  bool omega_given = false;             // the file had an omega column
};

struct Reference {
  ReferenceKind kind = ReferenceKind::kConstant;
  double amplitude = 0.0;     // rad (sine, chirp)
  double frequency_hz = 0.0;  // sine
  double offset = 0.0;        // rad (sine)
  double f0_hz = 0.0;         // chirp: frequency at t = 0
  double f1_hz = 0.0;         // chirp: frequency at the end of the horizon
  std::string path;           // csv: the file as named in the scenario
  std::shared_ptr<const ReferenceSamples> samples;  // csv: read with the scenario
};

// Reads a reference CSV: a header naming the columns t,theta or t,theta,omega, then
// rows of finite numbers with t strictly increasing. Throws std::runtime_error naming
// the file, the line and the problem.
ReferenceSamples read_reference_samples(const std::string& path);

// theta and omega of the reference at t in [0, horizon_s] (x_des's for constant).
struct ReferencePoint {
  double theta = 0.0;
  double omega = 0.0;
};
ReferencePoint reference_at(const Reference& r, double t, double horizon_s, const State& x_des);

// The reference at the knots t = k dt, k = 0..steps: x_des with theta and omega
// replaced. Empty for the constant kind (the cost then uses x_des).
std::vector<State> reference_states(const Reference& r, const State& x_des, double dt, int steps);

// Empty, or what is wrong, starting with `field "reference": `: amplitudes and
// frequencies finite and in range, the horizon within a CSV's time span, the angles
// within [-pi, pi] and the velocities within [-100, 100] rad/s.
std::string check_reference(const Reference& r, double horizon_s, double dt);

bool same_reference(const Reference& a, const Reference& b);

}  // namespace has
