#include "sim/disturbance.h"

namespace has {

double Disturbance::torque_at(double t) const {
  // Half a nanosecond of slack so that t = k dt lands on the intended side.
  constexpr double kEps = 5e-10;
  switch (kind) {
    case Kind::kNone: return 0.0;
    case Kind::kImpulse: return t + kEps >= time_s && t + kEps < time_s + duration_s ? torque : 0.0;
    case Kind::kStep: return t + kEps >= time_s ? torque : 0.0;
  }
  return 0.0;
}

std::string_view to_string(Disturbance::Kind kind) {
  switch (kind) {
    case Disturbance::Kind::kNone: return "none";
    case Disturbance::Kind::kImpulse: return "impulse";
    case Disturbance::Kind::kStep: return "step";
  }
  return "none";
}

std::optional<Disturbance::Kind> disturbance_kind_from_string(std::string_view name) {
  if (name == "none") return Disturbance::Kind::kNone;
  if (name == "impulse") return Disturbance::Kind::kImpulse;
  if (name == "step") return Disturbance::Kind::kStep;
  return std::nullopt;
}

}  // namespace has
