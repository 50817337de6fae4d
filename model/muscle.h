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
// The flag of muscle `muscle` (0 or 1) under p's law: slack_flag, or for
// SlackLaw::kGiven p.given_flags[muscle] with no slope.
SlackFlag string_flag(const PlantParameters& p, int muscle, double margin);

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
MuscleForce muscle_force(const PlantParameters& p, int muscle, double pressure, double length);
// muscle_force(...).force alone, to the bit: a rollout's step needs no partials.
double muscle_tension(const PlantParameters& p, int muscle, double pressure, double length);

// Second derivatives, for the exact Hessians of model/step_second_derivatives.h.
// d2h/dmargin2: 0 for the hard and given flags (off the kink), h (1 - h)(1 - 2h) / width^2
// for the logistic.
double slack_flag_curvature(SlackLaw law, double width, double margin);
// d2/dP2 of the curve: alpha keps (6 keps P - 4).
double muscle_curve_curvature(const PlantParameters& p, double pressure);

// The second partials of F = h(margin(P, length)) * curve(P).
struct MuscleForceCurvature {
  double d2force_dP2;
  double d2force_dP_dlength;
  double d2force_dlength2;
};
MuscleForceCurvature muscle_force_curvature(const PlantParameters& p, int muscle,
                                            double pressure, double length);

}  // namespace has
