// The paper's problems (Sec. IV-B, Table II) as TranscriptionProblems, built from the
// shipped MJCF the way app/ builds them: hard flag, explicit Euler, T = 1.5 s,
// dt = 0.01, Wx = diag(100, 20, 0, 0, 0).
#pragma once

#include "certify/transcription_problem.h"
#include "model/ankle_model.h"

namespace has::test {

inline const mjModel* shipped_model() {
  static const ModelPtr model = load_ankle_model(default_model_path());
  return model.get();
}

inline TranscriptionProblem paper_transcription(int which_case, ActuatorSet set,
                                                const Control& Wu = Control(0.1, 0.1, 1e-4)) {
  TranscriptionProblem problem;
  problem.x0 = which_case == 1 ? State(-0.7, 0.0, 0.0, 0.0, 0.0) : State(-1.0, 1.7, 0.0, 0.0, 0.0);
  problem.Wx = State(100.0, 20.0, 0.0, 0.0, 0.0);
  problem.Wu = Wu;
  problem.dt = 0.01;
  problem.horizon = 150;
  problem.bounds = read_control_bounds(shipped_model());
  problem.actuators = set;
  problem.plant = read_plant_parameters(shipped_model());
  problem.plant.slack = SlackLaw::kHard;
  problem.scheme = DiscreteScheme::kExplicitEuler;
  return problem;
}

}  // namespace has::test
