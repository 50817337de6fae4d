// A diagonal quadratic cost: the minimum-energy reaching cost of paper eq. (19) on the
// discrete trajectory (eq. 14), with a running state term for tracking:
//   J = (x_des - x_N)' Wx (x_des - x_N)
//     + dt sum_{k<N} [ u_k' Wu u_k + (x_k - r_k)' Wx_run (x_k - r_k) ]
// r_k = x_ref[k], the reference at t = k dt (x_des at every knot when x_ref is empty).
// The running state term is weighted by dt like eq. (19)'s control term, so that its
// weight means the same at any dt (a Riemann sum of the integral of the error).
#pragma once

#include <algorithm>
#include <vector>

#include "engine/cost.h"

namespace has::engine {

template <int NX, int NU>
struct QuadraticCost final : Cost<NX, NU> {
  using State = typename Dims<NX, NU>::State;
  using Control = typename Dims<NX, NU>::Control;

  State x_des = State::Zero();
  State Wx = State::Zero();       // diagonal of the terminal weight
  Control Wu = Control::Zero();   // diagonal of the control weight
  double dt = 0.01;
  State Wx_run = State::Zero();   // diagonal of the running state weight (0: eq. 19 as printed)
  std::vector<State> x_ref;       // r_k for k = 0..N (the last one repeats past its end)

  const State& reference(int k) const {
    if (x_ref.empty()) return x_des;
    return x_ref[static_cast<std::size_t>(std::clamp(k, 0, static_cast<int>(x_ref.size()) - 1))];
  }
  bool tracks() const { return (Wx_run.array() != 0.0).any(); }

  // The two parts of l_k: eq. (19)'s control term and the tracking term.
  double control_term(const Control& u) const { return dt * u.dot(Wu.cwiseProduct(u)); }
  double tracking_term(int k, const State& x) const {
    if (!tracks()) return 0.0;
    const State e = x - reference(k);
    return dt * e.dot(Wx_run.cwiseProduct(e));
  }

  double running(int k, const State& x, const Control& u) const override {
    return control_term(u) + tracking_term(k, x);
  }
  void running_derivatives(int k, const State& x, const Control& u,
                           KnotDerivatives<NX, NU>* d) const override {
    d->lu = 2.0 * dt * Wu.cwiseProduct(u);
    d->luu = (2.0 * dt * Wu).asDiagonal();
    d->cross_terms = false;
    d->state_terms = tracks();
    if (d->state_terms) {
      d->lx = 2.0 * dt * Wx_run.cwiseProduct(x - reference(k));
      d->lxx = (2.0 * dt * Wx_run).asDiagonal();
    }
  }
  double total(const std::vector<State>& states, const std::vector<Control>& controls) const override {
    double v = terminal(states.back());
    const bool tracking = tracks();
    for (int k = 0; k < static_cast<int>(controls.size()); ++k) {
      v += control_term(controls[k]) + (tracking ? tracking_term(k, states[k]) : 0.0);
    }
    return v;
  }
  double terminal(const State& x) const override {
    const State e = x_des - x;
    return e.dot(Wx.cwiseProduct(e));
  }
  void terminal_derivatives(const State& x, TerminalDerivatives<NX, NU>* d) const override {
    d->Vx = 2.0 * Wx.cwiseProduct(x - x_des);
    d->Vxx = (2.0 * Wx).asDiagonal();
  }
};

}  // namespace has::engine
