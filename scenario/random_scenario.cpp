#include "scenario/random_scenario.h"

#include <cmath>
#include <cstdio>

namespace has {
namespace {

// SplitMix64 (Steele, Lea and Flood 2014): small, fast, and fully specified.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double log_uniform(double lo_exp, double hi_exp) { return std::pow(10.0, uniform(lo_exp, hi_exp)); }
  bool chance(double p) { return uniform() < p; }

 private:
  std::uint64_t state_;
};

double zero_or(SplitMix64& rng, double p_zero, double lo, double hi) {
  return rng.chance(p_zero) ? 0.0 : rng.uniform(lo, hi);
}

}  // namespace

Scenario random_scenario(std::uint64_t seed, int index) {
  SplitMix64 rng(seed * 0x100000001b3ULL + static_cast<std::uint64_t>(index));
  rng.next();  // decorrelate neighbouring indices
  Scenario s;
  char name[48];
  std::snprintf(name, sizeof name, "random-%llu-%03d", static_cast<unsigned long long>(seed), index);
  s.name = name;
  const double set = rng.uniform();
  s.actuators = set < 1.0 / 3 ? ActuatorSet::kMotorOnly
                : set < 2.0 / 3 ? ActuatorSet::kPneumaticOnly : ActuatorSet::kHybrid;
  s.slack = rng.chance(0.6) ? SlackLaw::kHard : SlackLaw::kSmooth;
  s.dt = rng.chance(0.8) ? 0.01 : 0.005;
  s.horizon_s = std::round(rng.uniform(0.5, 3.0) / s.dt) * s.dt;

  s.x0 = State(rng.uniform(-1.2, 1.2), rng.uniform(-2.0, 2.0), zero_or(rng, 0.5, 0.0, 1.0),
               zero_or(rng, 0.5, 0.0, 1.0), zero_or(rng, 0.5, -1.0, 1.0));
  s.x_des = State(zero_or(rng, 0.3, -0.8, 0.8), zero_or(rng, 0.8, -1.0, 1.0), rng.uniform(0.0, 1.0),
                  rng.uniform(0.0, 1.0), rng.uniform(-1.0, 1.0));
  s.Wx = State(rng.log_uniform(0.0, 4.0), rng.log_uniform(-1.0, 3.0), 0.0, 0.0, 0.0);
  for (int k : {kP1, kP2, kCurrent}) s.Wx[k] = rng.chance(0.7) ? 0.0 : rng.log_uniform(-2.0, 2.0);
  s.Wu = Control(rng.log_uniform(-5.0, -1.0), rng.log_uniform(-5.0, -1.0), rng.log_uniform(-5.0, -1.0));

  if (rng.chance(0.1)) {
    s.backend = Backend::kMujoco;
    s.scheme = DiscreteScheme::kMujocoEuler;
  } else {
    s.scheme = rng.chance(0.2) ? DiscreteScheme::kMujocoEuler : DiscreteScheme::kExplicitEuler;
  }
  return s;
}

}  // namespace has
