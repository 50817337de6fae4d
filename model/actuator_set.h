// Actuator masks: which of the three actuators a plan may use (paper Sec. IV-B,
// "Motor", "Pneumatic", "P-E hybrid"). A masked control is held at exactly zero.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "model/plant_types.h"

namespace has {

enum class ActuatorSet { kHybrid, kMotorOnly, kPneumaticOnly };

// True when the actuator set lets control `index` (a ControlIndex) move.
bool control_enabled(ActuatorSet set, int index);

// Sets every masked control to zero; the others are left as they are.
Control apply_mask(ActuatorSet set, const Control& u);

// The scenario-file names: "hybrid", "motor", "pneumatic".
std::string_view to_string(ActuatorSet set);
std::optional<ActuatorSet> actuator_set_from_string(std::string_view name);

}  // namespace has
