#include "app/studio/parameter_help.h"

#include <array>

namespace has::studio {
namespace {

constexpr std::array<ParameterHelp, 19> kHelp = {{
    {"Lp", "model units (Lp/Rp in s)", "pressure lag of a muscle, eq. 1: Lp dP/dt = -Rp P + vv"},
    {"Rp", "model units", "pressure leak of a muscle, eq. 1 (time constant Lp/Rp, 1 s in Table I)"},
    {"alpha", "N per unit pressure", "muscle force gain, eq. 2: F = h (alpha (1 - eps)^2 P + beta P + gamma)"},
    {"beta", "N per unit pressure", "linear muscle force term, eq. 2"},
    {"gamma", "N", "constant muscle force term, eq. 2"},
    {"keps", "per unit pressure", "static contraction ratio eps = keps P of a muscle"},
    {"r", "m", "pulley radius, eq. 3: tau_a = r (F1 - F2)"},
    {"L0", "m", "muscle rest length: a string is taut while L0 eps >= +-r theta"},
    {"slack_width", "m", "logistic width of the smooth slack flag h (slack law 'smooth')"},
    {"Lm", "H (model units)", "motor inductance, eq. 4: Lm di/dt = -Rm i + vc + vm"},
    {"Rm", "ohm (model units)", "motor resistance, eq. 4 (time constant Lm/Rm, 0.01 s)"},
    {"vc", "V (model units)", "constant counter-electromotive term of the motor, eq. 4"},
    {"ki", "N m per unit current", "motor torque constant, eq. 5: tau_m = ki i"},
    {"tau_m_max", "N m", "motor torque limit |tau_m| (inf: none, the paper's setting)"},
    {"I", "kg m^2", "moment of inertia of the link about the joint, eq. 6"},
    {"mu", "N m s/rad", "viscous friction of the joint, eq. 6"},
    {"m", "kg", "mass of the link, eq. 6 (gravity torque m g s sin theta)"},
    {"s", "m", "joint axis to the link's centre of mass, eq. 6"},
    {"g", "m/s^2", "gravity (not in Table I)"},
}};

}  // namespace

const ParameterHelp* parameter_help(std::string_view name) {
  for (const ParameterHelp& h : kHelp)
    if (h.name == name) return &h;
  return nullptr;
}

}  // namespace has::studio
