// An independent first-order check of a control sequence, by single shooting: the
// gradient of the reduced cost V(u) = V(roll_out(u), u) from one adjoint pass
// through the exact Jacobians A_k, B_k, and its projection onto the control box.
#pragma once

#include <vector>

#include "certify/transcription_problem.h"

namespace has {

// dV/du_k for k = 0 .. N-1 under problem.plant:
//   p_N = 2 Wx (x_N - x_des),  g_k = 2 dt Wu u_k + B_k' p_{k+1},  p_k = A_k' p_{k+1}.
std::vector<Control> reduced_cost_gradient(const TranscriptionProblem& problem,
                                           const std::vector<Control>& controls);

// max over k, j of |clamp(u_kj - g_kj) - u_kj| (box of problem.bounds): |g| for a free
// component, 0 for one held at a bound by a gradient pushing outward (and at most its
// distance to that bound otherwise); masked controls count 0. Zero at a first-order
// stationary point of the box-constrained reduced problem.
double projected_gradient_norm(const TranscriptionProblem& problem,
                               const std::vector<Control>& controls);

}  // namespace has
