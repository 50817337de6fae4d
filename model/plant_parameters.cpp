#include "model/plant_parameters.h"

#include <cmath>
#include <utility>
#include <vector>

namespace has {

PlantParameters paper_parameters() { return PlantParameters{}; }

std::string check_plant_parameters(const PlantParameters& p) {
  const std::vector<std::pair<const char*, double>> finite = {
      {"Lp", p.Lp}, {"Rp", p.Rp},   {"alpha", p.alpha}, {"beta", p.beta}, {"gamma", p.gamma},
      {"keps", p.keps}, {"r", p.r}, {"L0", p.L0},       {"slack_width", p.slack_width},
      {"Lm", p.Lm}, {"Rm", p.Rm},   {"vc", p.vc},       {"ki", p.ki},     {"I", p.I},
      {"mu", p.mu}, {"m", p.m},     {"s", p.s},         {"g", p.g}};
  for (const auto& [name, value] : finite) {
    if (!std::isfinite(value)) return std::string("parameter ") + name + " is not finite";
  }
  if (std::isnan(p.tau_m_max)) return "parameter tau_m_max is NaN";
  const std::vector<std::pair<const char*, double>> positive = {
      {"Lp", p.Lp}, {"Lm", p.Lm}, {"I", p.I}, {"r", p.r}, {"L0", p.L0}, {"tau_m_max", p.tau_m_max}};
  for (const auto& [name, value] : positive) {
    if (!(value > 0.0)) return std::string("parameter ") + name + " must be positive";
  }
  if (p.slack == SlackLaw::kSmooth && !(p.slack_width > 0.0)) {
    return "parameter slack_width must be positive for the smooth slack law";
  }
  if (p.m < 0.0 || p.mu < 0.0) return "parameters m and mu must not be negative";
  return {};
}

}  // namespace has
