// The studio's figures, after the paper's: time courses like Fig. 4 (theta, omega, the
// motor voltage vm, the valve voltages vv1 and vv2, the pressures, and the torque split
// tau_a vs tau_m) and the phase plane like Fig. 3, each with the plan (thin, blue or
// pale) beside the trial executed so far (solid), and in the phase plane the three
// actuator sets of a comparison when one has been made; a tracking plan's reference
// in the angle plot; and the power spectra of the
// plan's tau_a and tau_m on log axes with the crossover frequency (app/plan_spectra.h).
#pragma once

#include <imgui.h>

#include "app/studio/plot_widget.h"
#include "app/studio/session.h"
#include "app/studio/spectra_cache.h"

namespace has::studio {

// The reference a tracking plan follows, theta_r at its knots t = k dt (k = 0..N), held
// at its last sample to t_end (as the cost and MPC hold it); empty for a point-to-point
// plan. The angle plot draws it dashed, in kReferenceColour.
inline constexpr ImU32 kReferenceColour = IM_COL32(40, 230, 230, 255);
PlotSeries reference_series(const PublishedPlan& plan, double dt, double t_end);

class StudioPlots {
 public:
  // Draws the figures as one fixed ImGui window at `pos` with `size`.
  void draw(const StudioSession& session, ImVec2 pos, ImVec2 size);

 private:
  const PlantParameters& plant(const StudioSession& session);
  void draw_spectrum(const StudioSession& session, ImVec2 size);

  int plant_generation_ = -1;
  PlantParameters plant_;
  SpectraCache spectra_;  // the main plan's, once per plan
};

}  // namespace has::studio
