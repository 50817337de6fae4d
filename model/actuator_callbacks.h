// MuJoCo actuator callbacks for the hybrid ankle: eqs. (1) and (4) as user dynamics,
// eq. (2) with the slack flag as user gain and bias (force = gain * act + bias).
//
// MuJoCo 2.2.2 holds one global pointer per callback, so these read every parameter
// from the mjModel they are given (layout in model/mjcf_layout.h) and keep no state:
// several models, and several threads stepping their own mjData, can share them.
#pragma once

#include <mujoco/mujoco.h>

#include "model/plant_parameters.h"

namespace has {

// Installs the three callbacks after checking (check_ankle_model) that the model's
// actuators are the ones they expect. Throws ModelError with the reason otherwise.
// Installing is idempotent and safe to repeat for every model that is loaded.
void install_actuator_callbacks(const mjModel* m);

// The muscle parameters of valve actuator `id` as the callbacks read them (alpha,
// beta, gamma, keps, L0, the slack law and width); the other fields keep their
// defaults. read_plant_parameters() builds on it, so both read the same slots.
PlantParameters read_valve_parameters(const mjModel* m, int id);

// The callbacks themselves, exposed for tests.
mjtNum ankle_actuator_dynamics(const mjModel* m, const mjData* d, int id);
mjtNum ankle_actuator_gain(const mjModel* m, const mjData* d, int id);
mjtNum ankle_actuator_bias(const mjModel* m, const mjData* d, int id);

}  // namespace has
