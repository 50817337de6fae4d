#include "model/muscle.h"

#include <cmath>

namespace has {

double string_margin(const PlantParameters& p, double pressure, double length) {
  return p.L0 * p.keps * pressure - length;
}

SlackFlag slack_flag(SlackLaw law, double width, double margin) {
  if (law == SlackLaw::kHard) return {margin >= 0.0 ? 1.0 : 0.0, 0.0};
  // Logistic written to stay finite for any margin (no exp overflow).
  const double z = margin / width;
  const double h = z >= 0.0 ? 1.0 / (1.0 + std::exp(-z)) : std::exp(z) / (1.0 + std::exp(z));
  return {h, h * (1.0 - h) / width};
}

SlackFlag string_flag(const PlantParameters& p, int muscle, double margin) {
  if (p.slack == SlackLaw::kGiven) return {p.given_flags[muscle], 0.0};
  return slack_flag(p.slack, p.slack_width, margin);
}

MuscleCurve muscle_curve(const PlantParameters& p, double pressure) {
  const double contraction = 1.0 - p.keps * pressure;  // 1 - eps
  const double force =
      p.alpha * contraction * contraction * pressure + p.beta * pressure + p.gamma;
  // d/dP [alpha (1 - kP)^2 P] = alpha (1 - kP)(1 - 3kP)
  const double slope = p.alpha * contraction * (1.0 - 3.0 * p.keps * pressure) + p.beta;
  return {force, slope};
}

MuscleForce muscle_force(const PlantParameters& p, int muscle, double pressure, double length) {
  const MuscleCurve curve = muscle_curve(p, pressure);
  const SlackFlag flag = string_flag(p, muscle, string_margin(p, pressure, length));
  const double dmargin_dP = p.L0 * p.keps;
  return {flag.h * curve.force,
          flag.h * curve.dforce_dP + curve.force * flag.dh_dmargin * dmargin_dP,
          -curve.force * flag.dh_dmargin, flag.h};
}

double muscle_tension(const PlantParameters& p, int muscle, double pressure, double length) {
  const double force = muscle_curve(p, pressure).force;
  return string_flag(p, muscle, string_margin(p, pressure, length)).h * force;
}

double slack_flag_curvature(SlackLaw law, double width, double margin) {
  if (law != SlackLaw::kSmooth) return 0.0;
  const double h = slack_flag(law, width, margin).h;
  return h * (1.0 - h) * (1.0 - 2.0 * h) / (width * width);
}

double muscle_curve_curvature(const PlantParameters& p, double pressure) {
  // d/dP [alpha (1 - kP)(1 - 3kP) + beta] = alpha (-k (1 - 3kP) - 3k (1 - kP))
  return p.alpha * p.keps * (6.0 * p.keps * pressure - 4.0);
}

MuscleForceCurvature muscle_force_curvature(const PlantParameters& p, int muscle,
                                            double pressure, double length) {
  const MuscleCurve curve = muscle_curve(p, pressure);
  const double margin = string_margin(p, pressure, length);
  const SlackFlag flag = string_flag(p, muscle, margin);
  const double d2h = slack_flag_curvature(p.slack, p.slack_width, margin);
  const double a = p.L0 * p.keps;  // dmargin/dP; dmargin/dlength = -1
  const double c2 = muscle_curve_curvature(p, pressure);
  return {flag.h * c2 + 2.0 * curve.dforce_dP * flag.dh_dmargin * a + curve.force * d2h * a * a,
          -curve.dforce_dP * flag.dh_dmargin - curve.force * d2h * a,
          curve.force * d2h};
}

}  // namespace has
