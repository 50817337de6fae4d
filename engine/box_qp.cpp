#include "engine/box_qp.h"

#include <algorithm>

namespace has {
namespace {

constexpr int kMaxIterations = 100;
constexpr double kGradientTolerance = 1e-10;
constexpr double kArmijo = 0.1;
constexpr double kStepDecrease = 0.6;
constexpr double kMinStep = 1e-20;

double objective(const ControlHessian& H, const Control& g, const Control& x) {
  return 0.5 * x.dot(H * x) + g.dot(x);
}

Control project(const Control& x, const Control& lower, const Control& upper) {
  return x.cwiseMax(lower).cwiseMin(upper);
}

// A control is held by its bound when it sits there and the gradient pushes outward.
ControlMask free_set(const Control& x, const Control& grad, const Control& lower,
                     const Control& upper) {
  ControlMask free{};
  for (int k = 0; k < kControlDim; ++k) {
    const bool at_lower = x[k] <= lower[k] && grad[k] > 0.0;
    const bool at_upper = x[k] >= upper[k] && grad[k] < 0.0;
    free[k] = !(at_lower || at_upper) && lower[k] < upper[k];
  }
  return free;
}

Control zero_fixed(Control v, const ControlMask& free) {
  for (int k = 0; k < kControlDim; ++k) if (!free[k]) v[k] = 0.0;
  return v;
}

// The Newton point with only the pinned controls (lower == upper) fixed. When it lies
// in the box it is the solution, and its factor is the one the gains need: the common
// case in the backward pass, done with one Cholesky factorisation.
bool interior_newton_point(const ControlHessian& H, const Control& g, const Control& lower,
                           const Control& upper, BoxQpResult* result) {
  ControlMask movable{};
  for (int k = 0; k < kControlDim; ++k) movable[k] = lower[k] < upper[k];
  result->factor.compute(restrict_to_free(H, movable));
  if (result->factor.info() != Eigen::Success) return false;
  Control pinned = Control::Zero();
  for (int k = 0; k < kControlDim; ++k) if (!movable[k]) pinned[k] = lower[k];
  const Control x = pinned + result->factor.solve(zero_fixed(-(g + H * pinned), movable));
  if ((x.array() < lower.array()).any() || (x.array() > upper.array()).any()) return false;
  result->x = x;
  result->free = movable;
  result->factor_free = movable;
  return true;
}

}  // namespace

ControlHessian restrict_to_free(const ControlHessian& H, const ControlMask& free) {
  ControlHessian R = H;
  for (int k = 0; k < kControlDim; ++k) {
    if (free[k]) continue;
    R.row(k).setZero();
    R.col(k).setZero();
    R(k, k) = 1.0;
  }
  return R;
}

BoxQpResult solve_box_qp(const ControlHessian& H, const Control& g, const Control& lower,
                         const Control& upper, const Control& warm) {
  BoxQpResult result;
  if (interior_newton_point(H, g, lower, upper, &result)) return result;
  Control x = project(warm, lower, upper);
  for (result.iterations = 0; result.iterations < kMaxIterations; ++result.iterations) {
    const Control grad = g + H * x;
    result.free = free_set(x, grad, lower, upper);
    const Control free_grad = zero_fixed(grad, result.free);
    if (free_grad.norm() < kGradientTolerance) break;

    result.factor.compute(restrict_to_free(H, result.free));
    result.factor_free = result.free;
    if (result.factor.info() != Eigen::Success) {
      result.status = BoxQpStatus::kNotPositiveDefinite;
      break;
    }
    // Newton step on the free controls, the fixed ones held where they are.
    const Control direction = -result.factor.solve(free_grad);
    const double slope = direction.dot(grad);
    if (slope >= 0.0) break;
    const double value = objective(H, g, x);
    double step = 1.0;
    Control candidate = project(x + direction, lower, upper);
    while ((objective(H, g, candidate) - value) / (step * slope) < kArmijo) {
      step *= kStepDecrease;
      if (step < kMinStep) {
        result.status = BoxQpStatus::kNoDescent;
        result.x = x;
        return result;
      }
      candidate = project(x + step * direction, lower, upper);
    }
    x = candidate;
  }
  if (result.iterations == kMaxIterations) result.status = BoxQpStatus::kMaxIterations;
  result.x = x;
  // The factor must be the final free block's (the loop can stop before factoring it).
  if (result.status != BoxQpStatus::kNotPositiveDefinite && result.factor_free != result.free) {
    result.factor.compute(restrict_to_free(H, result.free));
    result.factor_free = result.free;
    if (result.factor.info() != Eigen::Success) result.status = BoxQpStatus::kNotPositiveDefinite;
  }
  return result;
}

}  // namespace has
