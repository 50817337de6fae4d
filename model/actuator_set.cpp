#include "model/actuator_set.h"

namespace has {

bool control_enabled(ActuatorSet set, int index) {
  const bool is_valve = index == kValve1 || index == kValve2;
  switch (set) {
    case ActuatorSet::kHybrid: return true;
    case ActuatorSet::kMotorOnly: return !is_valve;
    case ActuatorSet::kPneumaticOnly: return is_valve;
  }
  return true;
}

Control apply_mask(ActuatorSet set, const Control& u) {
  Control masked = u;
  for (int k = 0; k < kControlDim; ++k) {
    if (!control_enabled(set, k)) masked[k] = 0.0;
  }
  return masked;
}

std::string_view to_string(ActuatorSet set) {
  switch (set) {
    case ActuatorSet::kHybrid: return "hybrid";
    case ActuatorSet::kMotorOnly: return "motor";
    case ActuatorSet::kPneumaticOnly: return "pneumatic";
  }
  return "hybrid";
}

std::optional<ActuatorSet> actuator_set_from_string(std::string_view name) {
  if (name == "hybrid") return ActuatorSet::kHybrid;
  if (name == "motor") return ActuatorSet::kMotorOnly;
  if (name == "pneumatic") return ActuatorSet::kPneumaticOnly;
  return std::nullopt;
}

}  // namespace has
