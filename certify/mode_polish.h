// The mode-schedule polish: the certificate's answer to the hard string flag.
//
// Under the hard law (eq. 2's h in {0, 1}) the dynamics jump where a string goes taut,
// and IPOPT's line search stalls on the jumps. Held to one mode schedule (which
// strings are taut at each knot, ipopt_solve.h's ModeSchedule) the problem is smooth:
// the flags are constants and the states are kept consistent with them by linear
// constraints on the string margins. IPOPT solves that to its tolerance. Neighbouring
// schedules are then tried, first improvement kept, never one visited before: a
// contiguous run of knots whose schedule rows are active (the optimum presses against
// a switch there, the harder the earlier), and each switch moved one knot earlier or
// later (discrete switching times, which no multiplier prices; the nearer the flipped
// knot's margin is to zero, the earlier). The polish ends at a schedule no neighbour of
// which is cheaper, or at its solve budget.
//
// The result is never worse than the controls given (their own cost is the first
// candidate), and every cost is the controls re-rolled under the hard law.
#pragma once

#include <string>
#include <vector>

#include "certify/ipopt_solve.h"
#include "certify/transcription_problem.h"

namespace has {

struct ModePolishOptions {
  // Each fixed-mode problem is smooth: converged to the final stage's tolerance.
  SolveSettings solve = {1e-10, 1e-10, 200};  // no CPU cap (ipopt_solve.h)
  int max_solves = 24;  // IPOPT solves per polish, the first one included
  // A schedule row is active when its margin lies within this of its bound (string
  // length units; the margins are O(0.1) on the paper's plant).
  double active_tolerance = 1e-6;
};

struct ModePolishResult {
  std::vector<Control> controls;  // the cheapest found (the given ones if none cheaper)
  double cost = 0.0;              // re-rolled under the hard law
  double given_cost = 0.0;        // the given controls' re-rolled cost
  int solves = 0;
  int iterations = 0;             // IPOPT iterations over the solves
  int flips_kept = 0;             // flipped runs that lowered the cost
  // max_solves ended it with neighbours of the last schedule unsolved: a cheaper
  // schedule may lie nearby (false at a schedule with no cheaper neighbour).
  bool exhausted = false;
  KktResiduals kkt;               // of the fixed-mode solve that gave `controls` (NaN: given)
  std::string status;             // that solve's IPOPT status; "given" if none improved
  double ms = 0.0;
};

// The hard law's flags at each knot of `states` (N + 1 states; N entries).
ModeSchedule hard_mode_schedule(const TranscriptionProblem& problem,
                                const std::vector<State>& states);

// Polishes `controls` (N controls) for a problem under the hard law. Throws
// std::invalid_argument when the problem's law is not the hard one.
ModePolishResult polish_mode_schedule(const TranscriptionProblem& problem,
                                      const std::vector<Control>& controls,
                                      const ModePolishOptions& options = {});

}  // namespace has
