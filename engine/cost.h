// The cost as the engine sees it (paper eq. 14 in general form):
//   J = sum_{k<N} l_k(x_k, u_k) + V_N(x_N)
// with, per knot, l and its derivatives lx, lu, lxx, lux, luu, and at the end V, Vx,
// Vxx. The backward pass adds them to the dynamics' terms (Q_x = l_x + A'V_x, ...).
#pragma once

#include <vector>

#include "engine/plant.h"

namespace has::engine {

template <int NX, int NU>
struct KnotDerivatives {
  using D = Dims<NX, NU>;
  // A cost may clear these where the terms are zero at the knot (eq. 19 has no state
  // term): the solver then neither reads nor adds lx, lxx (state_terms) or lux
  // (cross_terms), and the cost need not write them.
  bool state_terms = true;
  bool cross_terms = true;
  typename D::State lx;
  typename D::Control lu;
  typename D::StateMatrix lxx;
  typename D::FeedbackGain lux;  // d2 l / du dx
  typename D::ControlHessian luu;
};

template <int NX, int NU>
struct TerminalDerivatives {
  using D = Dims<NX, NU>;
  typename D::State Vx;
  typename D::StateMatrix Vxx;
};

template <int NX, int NU>
class Cost {
 public:
  using State = typename Dims<NX, NU>::State;
  using Control = typename Dims<NX, NU>::Control;

  virtual ~Cost() = default;

  // l_k(x, u) at knot k in [0, N), and its derivatives written into *d (every field
  // whose flag is set; lu and luu always).
  virtual double running(int k, const State& x, const Control& u) const = 0;
  virtual void running_derivatives(int k, const State& x, const Control& u,
                                   KnotDerivatives<NX, NU>* d) const = 0;
  // V_N(x) and its derivatives.
  virtual double terminal(const State& x) const = 0;
  virtual void terminal_derivatives(const State& x, TerminalDerivatives<NX, NU>* d) const = 0;

  // J of a trajectory: N + 1 states, N controls. Virtual so that a cost can sum its
  // knots without a virtual call per knot (the line search calls this per trial).
  virtual double total(const std::vector<State>& states, const std::vector<Control>& controls) const {
    double v = terminal(states.back());
    for (int k = 0; k < static_cast<int>(controls.size()); ++k) v += running(k, states[k], controls[k]);
    return v;
  }
};

}  // namespace has::engine
