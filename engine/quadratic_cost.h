// The minimum-energy reaching cost of paper eq. (19) on the discrete trajectory (eq. 14):
//   V = (x_des - x_N)' Wx (x_des - x_N) + dt * sum_k u_k' Wu u_k
// with diagonal weights, and its derivatives for the backward pass (eq. 15).
#pragma once

#include <vector>

#include "model/plant_types.h"

namespace has {

struct QuadraticCost {
  State x_des = State::Zero();
  State Wx = State::Zero();      // diagonal of the terminal weight
  Control Wu = Control::Zero();  // diagonal of the control weight, order (vv1, vv2, vm)
  double dt = 0.01;

  double running(const Control& u) const { return dt * u.dot(Wu.cwiseProduct(u)); }
  double terminal(const State& x) const {
    const State e = x_des - x;
    return e.dot(Wx.cwiseProduct(e));
  }
  // Gradient and (diagonal) Hessian of the running term in u.
  Control running_gradient(const Control& u) const { return 2.0 * dt * Wu.cwiseProduct(u); }
  Control running_hessian() const { return 2.0 * dt * Wu; }
  // Gradient and (diagonal) Hessian of the terminal term in x.
  State terminal_gradient(const State& x) const { return 2.0 * Wx.cwiseProduct(x - x_des); }
  State terminal_hessian() const { return 2.0 * Wx; }

  double total(const std::vector<State>& states, const std::vector<Control>& controls) const;
};

}  // namespace has
