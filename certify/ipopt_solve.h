// One IPOPT solve of the direct transcription (certify/transcription_nlp.h) under a
// given plant (slack law and width): the building block of the certificate's
// continuation. IPOPT prints nothing (print_level 0, sb yes) and reads no option file.
// Safe to call from several threads: the IPOPT solves themselves take turns (MUMPS),
// so threads gain nothing but do no harm.
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "certify/transcription_problem.h"

namespace has {

// A full primal point: N + 1 states (states[0] = x0) and N controls. The states need
// not satisfy the dynamics (an infeasible start is allowed).
struct TranscriptionGuess {
  std::vector<State> states;
  std::vector<Control> controls;
};

struct SolveSettings {
  double tol = 1e-10;         // IPOPT tol (scaled NLP error)
  double constr_viol_tol = 1e-10;
  int max_iterations = 400;
  // CPU time of the solving thread, checked every iteration (kNoCpuCap: none). Any
  // finite cap makes the answer depend on the machine: a slower core, or a busy
  // hyperthread sibling, stops the same solve at an earlier iterate. The certificate's
  // stages are bounded by max_iterations alone, so that the same problem gives the
  // same certificate everywhere.
  double max_cpu_seconds = kNoCpuCap;
  // A warm solve from a feasible guess that is a plan already (the certificate's start
  // from the ILQG plan, the single sets' optima): the objective is scaled to 1 at the
  // guess and the barrier falls monotonically from 1e-9 of it, so that the solve stays
  // in the guess's basin. The adaptive barrier of other warm solves left the plan
  // where the cost is small against it (docs/certificate.md).
  bool hold_guess = false;

  static constexpr double kNoCpuCap = std::numeric_limits<double>::infinity();
};

// A mode of the hard string law along the horizon: which strings are taut at each
// knot (knot 0's follow from x0). Under a schedule the NLP's dynamics use these flags
// (SlackLaw::kGiven, smooth) and it gains the constraints that make each knot's
// state consistent with them: margin_i(x_k) >= kModeMargin where taut, <= -kModeMargin
// where slack (the margins are linear in x). A feasible point of it is a trajectory
// of the hard law.
struct ModeSchedule {
  std::vector<std::array<bool, 2>> taut;  // N entries, muscle 1 and muscle 2
};
// Kept off the switch point by more than IPOPT's bound relaxation (1e-8 relative) and
// the defects (1e-10), so that a re-roll under the hard law sees the same flags.
inline constexpr double kModeMargin = 1e-7;

// IPOPT's multipliers at a final iterate, to warm-start the next solve from:
// bounds (n each) and constraints (m).
struct Multipliers {
  std::vector<double> z_lower, z_upper, lambda;
};

// IPOPT's residuals at its final iterate, unscaled, max norms
// (IpoptCalculatedQuantities; over the free variables, fixed ones removed).
struct KktResiduals {
  double primal_infeasibility = 0.0;
  double dual_infeasibility = 0.0;
  double complementarity = 0.0;
};

struct StageSolution {
  TranscriptionGuess point;    // IPOPT's final iterate
  double objective = 0.0;      // V at that iterate (constraints may be violated)
  std::string status;          // "success", "max_iterations", "cpu_time", ...
  bool success = false;        // IPOPT's SUCCESS (tol met)
  int iterations = 0;
  double ms = 0.0;
  KktResiduals kkt;
  Multipliers multipliers;
};

// CPU seconds the calling thread has used (CLOCK_THREAD_CPUTIME_ID).
double thread_cpu_seconds();

// Cold (warm == null): IPOPT's own initialisation, which moves the guess into the
// interior of the box and starts the barrier at mu 0.1, a global-ish first look.
// Warm: the guess and these multipliers kept as they are (bound pushes 1e-9) and the
// barrier started at mu 1e-6, a local polish that stays in the guess's basin. A warm
// solve with empty multipliers starts them from IPOPT's defaults. With `modes`, the
// stage plant's slack law is replaced by the schedule (ModeSchedule); its multipliers
// are then not those of the schedule-free NLP (more constraints).
StageSolution solve_transcription(const TranscriptionProblem& problem,
                                  const PlantParameters& stage_plant,
                                  const TranscriptionGuess& guess, const SolveSettings& settings,
                                  const Multipliers* warm = nullptr,
                                  const ModeSchedule* modes = nullptr);

}  // namespace has
