#include "model/plant_parameters.h"

#include <cmath>
#include <utility>
#include <vector>

namespace has {

PlantParameters paper_parameters() { return PlantParameters{}; }

namespace {
using Member = double PlantParameters::*;
const std::vector<std::pair<std::string_view, Member>>& named_members() {
  static const std::vector<std::pair<std::string_view, Member>> members = {
      {"Lp", &PlantParameters::Lp},       {"Rp", &PlantParameters::Rp},
      {"alpha", &PlantParameters::alpha}, {"beta", &PlantParameters::beta},
      {"gamma", &PlantParameters::gamma}, {"keps", &PlantParameters::keps},
      {"r", &PlantParameters::r},         {"L0", &PlantParameters::L0},
      {"slack_width", &PlantParameters::slack_width},
      {"Lm", &PlantParameters::Lm},       {"Rm", &PlantParameters::Rm},
      {"vc", &PlantParameters::vc},       {"ki", &PlantParameters::ki},
      {"tau_m_max", &PlantParameters::tau_m_max},
      {"I", &PlantParameters::I},         {"mu", &PlantParameters::mu},
      {"m", &PlantParameters::m},         {"s", &PlantParameters::s},
      {"g", &PlantParameters::g}};
  return members;
}
}  // namespace

double* parameter_by_name(PlantParameters& p, std::string_view name) {
  for (const auto& [key, member] : named_members()) {
    if (key == name) return &(p.*member);
  }
  return nullptr;
}

const std::vector<std::string_view>& parameter_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> out;
    for (const auto& entry : named_members()) out.push_back(entry.first);
    return out;
  }();
  return names;
}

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
  // Time constants Lp/Rp and Lm/Rm (eqs. 1, 4): a resistance <= 0 makes the pressure
  // or the current grow on its own (Rm = -1 gave a cost of 1.6e84). alpha <= 0 is a
  // muscle that pushes or gives no force (eq. 2).
  const std::vector<std::pair<const char*, double>> positive = {
      {"Lp", p.Lp}, {"Rp", p.Rp}, {"alpha", p.alpha}, {"Lm", p.Lm}, {"Rm", p.Rm},
      {"I", p.I},   {"r", p.r},   {"L0", p.L0},       {"tau_m_max", p.tau_m_max}};
  for (const auto& [name, value] : positive) {
    if (!(value > 0.0)) return std::string("parameter ") + name + " must be positive";
  }
  // tau_m = ki i (eq. 5): a motor with ki = 0 gives no torque at all.
  if (p.ki == 0.0) return "parameter ki must not be zero (the motor would give no torque)";
  if (p.beta < 0.0 || p.keps < 0.0) return "parameters beta and keps must not be negative";
  if (p.slack == SlackLaw::kSmooth && !(p.slack_width > 0.0)) {
    return "parameter slack_width must be positive for the smooth slack law";
  }
  for (double h : p.given_flags) {
    if (p.slack == SlackLaw::kGiven && h != 0.0 && h != 1.0) {
      return "parameter given_flags must be 0 or 1 for the given slack law";
    }
  }
  if (p.m < 0.0 || p.mu < 0.0) return "parameters m and mu must not be negative";
  return {};
}

}  // namespace has
