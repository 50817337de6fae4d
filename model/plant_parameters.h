// Every physical parameter of the hybrid ankle (paper Table I plus the choices the
// paper leaves open, see docs/model.md). The MJCF stores all of them; this struct is
// the analytic reference model's copy, read from a loaded mjModel by
// read_plant_parameters() (model/ankle_model.h).
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace has {

// How the string flag h_k of eq. (2) is evaluated.
enum class SlackLaw {
  kHard,    // h = 1 when the string margin >= 0, else 0 (the paper's flag)
  kSmooth,  // h = logistic(margin / slack_width): differentiable everywhere
  kGiven,   // h_k = given_flags[k], whatever the margin: one mode of the hard law held
            // fixed (certify/'s mode-schedule polish); never stored in the MJCF
};

struct PlantParameters {
  // Pneumatic muscles, eqs. (1) and (2).
  double Lp = 1.0;      // pressure "inductance": Lp dP/dt = -Rp P + vv
  double Rp = 1.0;
  double alpha = 100.0; // F = h (alpha (1 - eps)^2 P + beta P + gamma)
  double beta = 1.0;
  double gamma = 0.0;
  double keps = 0.5;    // static contraction ratio eps = keps P
  double r = 0.5;       // pulley radius, eq. (3): tau_a = r (F1 - F2)
  double L0 = 0.5;      // muscle rest length; the string is taut while L0 eps >= +-r theta
  SlackLaw slack = SlackLaw::kHard;
  double slack_width = 0.01;  // logistic width of the smooth flag, in string length units
  double given_flags[2] = {1.0, 1.0};  // kGiven: h of muscle 1 and muscle 2, each 0 or 1

  // DC motor, eqs. (4) and (5).
  double Lm = 0.01;     // Lm di/dt = -Rm i + vc + vm
  double Rm = 1.0;
  double vc = 0.01;     // constant counter-electromotive term
  double ki = 2.0;      // tau_m = ki i
  double tau_m_max = std::numeric_limits<double>::infinity();  // |tau_m| limit; inf = none

  // Rigid link, eqs. (6) and (7).
  double I = 1.0;       // moment of inertia about the joint axis
  double mu = 0.001;    // viscous joint friction
  double m = 1.0;       // mass
  double s = 0.25;      // joint axis to centre of mass
  double g = 9.81;      // gravity (not in Table I)
};

// The parameters by their names in Table I and docs ("Lp", "alpha", "tau_m_max", ...),
// for scenario overrides and the studio's editor. Null for an unknown name.
double* parameter_by_name(PlantParameters& p, std::string_view name);
// Every name parameter_by_name knows, in Table I order.
const std::vector<std::string_view>& parameter_names();

// The parameters of Table I with the defaults of docs/model.md.
PlantParameters paper_parameters();

// Empty when every parameter is finite and physically meaningful (positive Lp, Rp,
// Lm, Rm, alpha, inertia, radius, rest length, tau_m_max; ki != 0; beta, keps, m, mu
// >= 0; a positive width for the smooth flag); otherwise a message naming the first
// offending parameter.
std::string check_plant_parameters(const PlantParameters& p);

}  // namespace has
