// Disturbances for experiments: a torque on the joint, as an impulse (a short pulse)
// or a step (held from its start time on).
#pragma once

#include <optional>
#include <string_view>

namespace has {

struct Disturbance {
  enum class Kind { kNone, kImpulse, kStep };
  Kind kind = Kind::kNone;
  double time_s = 0.0;      // when it starts
  double torque = 0.0;      // N m, on the joint (positive drives theta up)
  double duration_s = 0.01; // length of an impulse; its angular impulse is torque * duration

  // The torque at simulation time t (applied over the step [t, t + dt)).
  double torque_at(double t) const;
};

std::string_view to_string(Disturbance::Kind kind);  // "none", "impulse", "step"
std::optional<Disturbance::Kind> disturbance_kind_from_string(std::string_view name);

}  // namespace has
