// The starting points of the certificate's multi-start (certify/certificate.h).
#pragma once

#include <string>
#include <vector>

#include "certify/ipopt_solve.h"
#include "certify/transcription_problem.h"

namespace has {

struct StartOptions {
  std::vector<double> co_contraction_levels = {0.3, 0.7};  // constant vv1 = vv2, when valves are on
  int random_starts = 3;        // seeded random piecewise-constant control sequences
  int random_pieces = 6;        // constant pieces per random sequence
  unsigned long seed = 20111026;
};

struct LabelledStart {
  std::string label;
  TranscriptionGuess guess;
  bool warm = false;  // a plan already: its first solve is a local polish (ipopt_solve.h)
};

// In this order: "ilqg" (the given controls rolled out, when non-null; warm: only
// polished under the requested law, certify/certificate.h), "zero"
// (zero controls rolled out), "straight line" (states x0 -> x_des linearly, zero
// controls: an infeasible start), "co-contraction L" for each level, "random S".
// Rollouts use problem.plant; every control is inside the effective box.
std::vector<LabelledStart> certificate_starts(const TranscriptionProblem& problem,
                                              const std::vector<Control>* ilqg_controls,
                                              const StartOptions& options);

}  // namespace has
