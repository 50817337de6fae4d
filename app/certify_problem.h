// From a scenario file to a certificate: the scenario's discrete problem as the
// certificate's TranscriptionProblem (certify/), and the plan-then-certify run that
// `hybrid-studio certify` and the optimality benchmark share.
#pragma once

#include <string_view>

#include "app/planning.h"
#include "certify/certificate.h"

namespace has {

// The same problem make_problem() gives the planner: x0, x_des, Wx, Wu, dt, horizon,
// the MJCF's ctrlrange, the mask, and planning_parameters() (the scenario's slack
// law, the MJCF's width). The MuJoCo back-end is certified on the reference model
// with the MuJoCo-Euler scheme, which matches mj_step to 4.5e-15 (tests/model).
TranscriptionProblem make_transcription_problem(const Scenario& scenario, const mjModel* m);

// "reference, euler scheme" or "reference, mujoco scheme": what the certificate ran.
std::string_view certificate_model_name(const TranscriptionProblem& problem);

struct CertifyOutcome {
  PlanOutcome plan;             // the default plan (or single-start), as `plan` makes it
  TranscriptionProblem problem;
  CertifyResult certificate;    // started from the plan's controls and the other starts
  double plan_ms = 0.0;
  double certify_ms = 0.0;
};

CertifyOutcome run_certify(const Scenario& scenario, const mjModel* m,
                           const EscapeOptions& escape = {}, const CertifyOptions& options = {});

// ilqg_cost / best_cost - 1, both re-rolled on the certificate's model: > 0 the plan
// is that much above the certificate's best, < 0 the plan beat every IPOPT start.
double certificate_gap(const CertifyResult& certificate);

}  // namespace has
