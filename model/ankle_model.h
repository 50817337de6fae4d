// Loading the hybrid ankle MJCF, checking that it is one, and moving parameters and
// states between an mjModel/mjData and the analytic reference's PlantParameters/State.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>

#include "model/plant_parameters.h"
#include "model/plant_types.h"

namespace has {

// Every failure to load or accept a model: the message names the file and the cause.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// The ankle model shipped in assets/.
std::string default_model_path();

// Parses and compiles an MJCF file, checks it (check_ankle_model) and installs the
// actuator callbacks. Throws ModelError: missing file, XML or compile error, a model
// that is not the hybrid ankle, a non-finite or meaningless parameter.
ModelPtr load_ankle_model(const std::string& path);

// Empty when the model has the structure the callbacks and the reference model
// assume (one hinge, three user actuators valve/valve/motor on it with activations,
// Euler integrator, COM hanging below the axis, finite parameters); otherwise the
// first problem found, in words.
std::string check_ankle_model(const mjModel* m);

// The plant parameters stored in the model (layout in model/mjcf_layout.h). I is the
// joint-space inertia MuJoCo computes (body inertia plus m s^2 plus armature).
PlantParameters read_plant_parameters(const mjModel* m);

// Writes the actuator, joint and gravity parameters back into the model, so that a
// simulation can run with edited (or deliberately mismatched) values. The inertial
// parameters I, m, s are written as the body's mass, COM offset and inertia.
void write_plant_parameters(const PlantParameters& p, mjModel* m);

// The control box of the model's ctrlrange (the paper's bounds in assets/ankle.xml).
ControlBounds read_control_bounds(const mjModel* m);

// The reference state of a MuJoCo state and back: qpos, qvel, act.
State read_state(const mjModel* m, const mjData* d);
void write_state(const mjModel* m, const State& x, mjData* d);

}  // namespace has
