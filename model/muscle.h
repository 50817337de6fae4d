// The pneumatic muscle on its slack-able string: paper eq. (2) and the string flag h.
// Plain functions of scalars, shared by the MuJoCo callbacks and the analytic model,
// each with the derivatives the reference Jacobians need.
#pragma once

#include "model/plant_parameters.h"

namespace has {

// The string of muscle k is taut while its margin L0 eps_k - length_k is >= 0, where
// length_k = +r theta for muscle 1 and -r theta for muscle 2 (the pulley side it wraps;
// in the MJCF this is the actuator length gear * theta with gear = +-r).
double string_margin(const PlantParameters& p, double pressure, double length);

struct SlackFlag {
  double h;        // the flag in [0, 1]
  double dh_dmargin;
};
SlackFlag slack_flag(SlackLaw law, double width, double margin);

// The tension-free part of eq. (2): alpha (1 - keps P)^2 P + beta P + gamma,
// which peaks at P = 1 / (3 keps) (2/3 with Table I).
struct MuscleCurve {
  double force;
  double dforce_dP;
};
MuscleCurve muscle_curve(const PlantParameters& p, double pressure);

// The force eq. (2) puts on the string, F = h * muscle_curve, with its partials.
struct MuscleForce {
  double force;
  double dforce_dP;       // through the curve and through the flag (eps depends on P)
  double dforce_dlength;  // through the flag only
  double h;
};
MuscleForce muscle_force(const PlantParameters& p, double pressure, double length);

}  // namespace has
