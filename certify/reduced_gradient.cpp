#include "certify/reduced_gradient.h"

#include <algorithm>
#include <cmath>

namespace has {

std::vector<Control> reduced_cost_gradient(const TranscriptionProblem& problem,
                                           const std::vector<Control>& controls) {
  const std::vector<State> states = roll_out(problem, problem.plant, controls);
  const int N = static_cast<int>(controls.size());
  std::vector<Control> gradient(N);
  State costate = 2.0 * problem.Wx.cwiseProduct(states[N] - problem.x_des);
  StateMatrix A;
  ControlMatrix B;
  for (int k = N - 1; k >= 0; --k) {
    discrete_step(problem.plant, problem.scheme, problem.dt, states[k], controls[k], &A, &B);
    gradient[k] = 2.0 * problem.dt * problem.Wu.cwiseProduct(controls[k]) + B.transpose() * costate;
    costate = A.transpose() * costate;
  }
  return gradient;
}

double projected_gradient_norm(const TranscriptionProblem& problem,
                               const std::vector<Control>& controls) {
  const std::vector<Control> gradient = reduced_cost_gradient(problem, controls);
  const ControlBounds box = problem.effective_bounds();
  double norm = 0.0;
  for (std::size_t k = 0; k < controls.size(); ++k) {
    for (int j = 0; j < kControlDim; ++j) {
      if (!control_enabled(problem.actuators, j)) continue;
      const double u = controls[k][j];
      const double projected = std::clamp(u - gradient[k][j], box.lower[j], box.upper[j]);
      norm = std::max(norm, std::abs(projected - u));
    }
  }
  return norm;
}

}  // namespace has
