// The files of one plan: DIR/summary.json, DIR/trajectory.csv and DIR/spectra.csv (the
// torques' power spectra, app/plan_spectra.h).
//
// trajectory.csv has the header t,theta,omega,P1,P2,i,vv1,vv2,vm,tau_a,tau_m,h1,h2
// (a tracking plan adds theta_ref,omega_ref: its reference at each knot):
// one row per control step k (the state x_k, the control u_k applied from it, the
// torques and string flags at x_k), then the final state x_N with the control
// columns empty. Every number is written so that it reads back as the same double.
// The folder may also hold the plan's figure (kPlanFigureName, drawn from the three
// files by `hybrid-studio figure`); writing a new plan removes it with the old set.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "app/plan_spectra.h"
#include "app/planning.h"
#include "app/trajectory_csv.h"

namespace has {

// The figure `hybrid-studio figure DIR` draws into a plan folder.
inline constexpr std::string_view kPlanFigureName = "tracking.png";

// The summary as JSON text: cost, iterations, converged, termination, solve_ms, Um,
// Ua, final_state, the starts tried, the cost history, the spectra (plan_spectra.h:
// the crossover frequency, the motor's share per octave) and the settings (the
// scenario in the scenario-file schema). `iterations` counts the winning start's ILQG
// iterations over all its continuation stages; `cost_history` is that of its last
// stage (the one under the requested slack law), whose costs are comparable.
std::string plan_summary_json(const PlanOutcome& outcome);
std::string plan_trajectory_csv(const PlanOutcome& outcome);

// The spectra of the plan's tau_a and tau_m (the trajectory.csv columns, all N + 1 rows)
// and spectra.csv from them.
PlanSpectra outcome_spectra(const PlanOutcome& outcome);
std::string plan_spectra_csv(const PlanOutcome& outcome);

// The trajectory.csv of any planned trajectory (N + 1 states, N controls, step dt),
// torques and flags evaluated under `parameters`, with the reference columns when
// given: what plan_trajectory_csv writes, shared with `certify`.
std::string planned_trajectory_csv(const std::vector<State>& states,
                                   const std::vector<Control>& controls, double dt,
                                   const PlantParameters& parameters,
                                   const ReferenceColumns* reference = nullptr);

// Creates `folder` if missing and checks that it holds nothing but a plan's three files
// (write_plan_files replaces the folder as a whole). Throws OutputError naming it.
void ensure_plan_folder(const std::string& folder);

// Replaces the three files in `folder` (created if missing) as one (files/atomic_folder.h): a
// reader, a kill or a full disk leaves the old pair or the new pair, never a mix.
// Throws OutputError, also for a summary holding a number that is not finite.
void write_plan_files(const PlanOutcome& outcome, const std::string& folder);

}  // namespace has
