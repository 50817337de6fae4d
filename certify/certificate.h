// The certificate: an independent check of a plan's optimality by direct
// transcription and IPOPT (certify/ipopt_solve.h), sharing no search code with
// engine/. From every start (certify/certificate_starts.h) it runs a continuation of
// IPOPT solves, the smooth slack flag narrowing stage by stage to the requested law,
// each stage warm-started from the previous one. Every stage's controls are re-rolled
// through discrete_step under the requested law from x0 and costed; the cheapest is
// kept (usually the last stage; a hard-flag stage can end worse than the narrow
// smooth one before it, since the hard flag's kinks defeat IPOPT's line search).
// That re-rolled cost is the reported one, so a violated constraint can never make a
// start look cheaper. IPOPT solves run one after another (Debian's MUMPS is
// not known to be thread-safe).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "certify/certificate_starts.h"
#include "certify/ipopt_solve.h"
#include "certify/mode_polish.h"
#include "certify/transcription_problem.h"

namespace has {

struct CertifyOptions {
  // Smooth-flag widths before the requested law, widest first; for a smooth request
  // only the widths wider than its own are used.
  std::vector<double> continuation_widths = {0.05, 0.02, 0.01, 0.005};
  // A smooth stage converges in 20 to 60 iterations on the paper's runs; a hard-flag
  // stage that has not converged by 100 is cycling on the flag's jumps (more
  // iterations did not lower the re-rolled cost, docs/certificate.md).
  // Iteration caps only, no CPU-time caps: the certificate is the same on every
  // machine (ipopt_solve.h).
  SolveSettings stage = {1e-8, 1e-8, 100};          // the continuation stages
  SolveSettings final_stage = {1e-10, 1e-10, 100};  // under the requested law
  StartOptions starts;
  // For the hybrid: certify the motor-only and pneumatic-only problems first and
  // start from their optima too ("from motor", "from pneumatic").
  bool cross_starts = true;
  // Under the hard law: the mode-schedule polish (certify/mode_polish.h) of the
  // ILQG plan and of the cheapest `polished_starts` distinct other starts (IPOPT's run
  // from the plan is not one of them), each reported as a start "modes of LABEL".
  bool mode_polish = true;
  int polished_starts = 2;
  ModePolishOptions polish;
  // When the cheapest of those polishes ended on its solve budget
  // (ModePolishResult::exhausted), it is polished on from its controls with this
  // budget, as the start "extended modes of LABEL" (0: not). From the plan of
  // random-2011-165, 24 solves reached 0.0432483 and 73 reached 0.0389118, a schedule
  // with no cheaper neighbour (docs/optimality.md).
  int extended_polish_solves = 200;
};

struct CertifyStart {
  std::string label;
  double cost = 0.0;          // re-rolled under the requested law (honest)
  double ipopt_objective = 0.0;  // IPOPT's V at that stage's final iterate
  std::string kept_stage;     // the stage whose output is kept: "smooth 0.01", "hard", ...
  std::string status;         // IPOPT's status of that stage
  int iterations = 0;         // over all stages
  double ms = 0.0;            // over all stages (a cross start: its polish; the single
                              // set's certificate counts in total_ms only)
};

struct CertifyResult {
  std::vector<State> states;      // the best controls re-rolled from x0 (N + 1)
  std::vector<Control> controls;  // the best start's final IPOPT controls
  double best_cost = std::numeric_limits<double>::quiet_NaN();
  std::string best_start;
  // The given ILQG controls re-rolled and costed the same way; NaN when none given.
  double ilqg_cost = std::numeric_limits<double>::quiet_NaN();
  KktResiduals kkt;               // IPOPT's, at the final iterate of the solve kept
  std::string kkt_stage;          // that solve's slack law (its NLP's residuals)
  double projected_gradient = 0.0;     // reduced_gradient.h, at the best controls
  double max_constraint_violation = 0.0;  // max |x_{k+1} - F(x_k, u_k)| of IPOPT's best iterate
  std::vector<CertifyStart> starts;
  double total_ms = 0.0;
};

// `ilqg_controls` (N controls, or null) adds the ILQG plan as a start and fills
// ilqg_cost. Throws std::invalid_argument for a problem check_transcription_problem
// refuses or a plan of the wrong length.
CertifyResult certify(const TranscriptionProblem& problem,
                      const std::vector<Control>* ilqg_controls,
                      const CertifyOptions& options = {});

}  // namespace has
