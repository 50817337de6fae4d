// The definitions of engine/box_qp.h (templates; included by it).
#pragma once

#include <algorithm>
#include <type_traits>

namespace has::engine {
namespace box_qp_detail {

inline constexpr int kMaxIterations = 100;
inline constexpr double kGradientTolerance = 1e-10;
inline constexpr double kArmijo = 0.1;
inline constexpr double kStepDecrease = 0.6;
inline constexpr double kMinStep = 1e-20;

template <int N>
double objective(const BoxHessian<N>& H, const BoxVector<N>& g, const BoxVector<N>& x) {
  return 0.5 * x.dot(H * x) + g.dot(x);
}

template <int N>
BoxVector<N> project(const BoxVector<N>& x, const BoxVector<N>& lower, const BoxVector<N>& upper) {
  return x.cwiseMax(lower).cwiseMin(upper);
}

// A control is held by its bound when it sits there and the gradient pushes outward.
template <int N>
BoxMask<N> free_set(const BoxVector<N>& x, const BoxVector<N>& grad, const BoxVector<N>& lower,
                      const BoxVector<N>& upper) {
  BoxMask<N> free{};
  for (int k = 0; k < N; ++k) {
    const bool at_lower = x[k] <= lower[k] && grad[k] > 0.0;
    const bool at_upper = x[k] >= upper[k] && grad[k] < 0.0;
    free[k] = !(at_lower || at_upper) && lower[k] < upper[k];
  }
  return free;
}

template <int N>
BoxVector<N> zero_fixed(BoxVector<N> v, const BoxMask<N>& free) {
  for (int k = 0; k < N; ++k) if (!free[k]) v[k] = 0.0;
  return v;
}

// The Newton point with only the pinned controls (lower == upper) fixed. When it lies
// in the box it is the solution, and its factor is the one the gains need: the common
// case in the backward pass, done with one Cholesky factorisation.
template <int N>
bool interior_newton_point(const BoxHessian<N>& H, const BoxVector<N>& g, const BoxVector<N>& lower,
                           const BoxVector<N>& upper, BoxQpResult<N>* result) {
  BoxMask<N> movable{};
  for (int k = 0; k < N; ++k) movable[k] = lower[k] < upper[k];
  result->factor.ok = false;
  factor_free_block<N>(H, movable, movable, &result->factor);
  result->factor_free = movable;  // kept, or lent in part, to projected Newton's free set
  if (!result->factor.ok) return false;
  BoxVector<N> pinned = BoxVector<N>::Zero();
  for (int k = 0; k < N; ++k) if (!movable[k]) pinned[k] = lower[k];
  BoxVector<N> x = zero_fixed<N>(-(g + H * pinned), movable);
  solve_with_factor<N>(result->factor, &x);
  x += pinned;
  if ((x.array() < lower.array()).any() || (x.array() > upper.array()).any()) return false;
  result->x = x;
  result->free = movable;
  return true;
}

// The factor of H's block for `free`: the one already held when it was made for this
// free set (the same input gives the same factor; projected Newton seldom changes its
// free set once it has found it), else a new one that keeps what the held one shares.
template <int N>
void refactor_if_stale(const BoxHessian<N>& H, const BoxMask<N>& free, BoxQpResult<N>* result) {
  bool same = result->factor.ok;
  for (int k = 0; k < N && same; ++k) same = result->factor_free[k] == free[k];  // inline, not memcmp
  if (same) return;
  factor_free_block<N>(H, free, result->factor_free, &result->factor);
  result->factor_free = free;
}

}  // namespace box_qp_detail

template <int N, typename Rhs>
void solve_with_factor(const CholeskyFactor<N>& factor, Rhs* rhs) {
  const BoxHessian<N>& L = factor.L;  // L in the lower triangle
  const BoxVector<N>& inverse = factor.inverse_diagonal;
  Rhs& X = *rhs;
  for (int i = 0; i < N; ++i) {  // L Y = R, row by row over all columns
    for (int j = 0; j < i; ++j) X.row(i) -= L(i, j) * X.row(j);
    X.row(i) *= inverse[i];
  }
  for (int i = N - 1; i >= 0; --i) {  // L' X = Y
    for (int j = i + 1; j < N; ++j) X.row(i) -= L(j, i) * X.row(j);
    X.row(i) *= inverse[i];
  }
}

template <int N>
BoxHessian<N> restrict_to_free(const BoxHessian<N>& H, const std::type_identity_t<BoxMask<N>>& free) {
  BoxHessian<N> R = H;
  for (int k = 0; k < N; ++k) {
    if (free[k]) continue;
    R.row(k).setZero();
    R.col(k).setZero();
    R(k, k) = 1.0;
  }
  return R;
}

template <int N>
BoxQpResult<N> solve_box_qp(const BoxHessian<N>& H, const std::type_identity_t<BoxVector<N>>& g,
                            const std::type_identity_t<BoxVector<N>>& lower,
                            const std::type_identity_t<BoxVector<N>>& upper,
                            const std::type_identity_t<BoxVector<N>>& warm) {
  using namespace box_qp_detail;
  BoxQpResult<N> result;
  if (interior_newton_point<N>(H, g, lower, upper, &result)) return result;
  BoxVector<N> x = project<N>(warm, lower, upper);
  for (result.iterations = 0; result.iterations < kMaxIterations; ++result.iterations) {
    const BoxVector<N> grad = g + H * x;
    result.free = free_set<N>(x, grad, lower, upper);
    const BoxVector<N> free_grad = zero_fixed<N>(grad, result.free);
    if (free_grad.norm() < kGradientTolerance) break;

    refactor_if_stale<N>(H, result.free, &result);
    if (!result.factor.ok) {
      result.status = BoxQpStatus::kNotPositiveDefinite;
      break;
    }
    // Newton step on the free controls, the fixed ones held where they are.
    BoxVector<N> direction = -free_grad;
    solve_with_factor<N>(result.factor, &direction);
    const double slope = direction.dot(grad);
    if (slope >= 0.0) break;
    const double value = objective<N>(H, g, x);
    double step = 1.0;
    BoxVector<N> candidate = project<N>(x + direction, lower, upper);
    while ((objective<N>(H, g, candidate) - value) / (step * slope) < kArmijo) {
      step *= kStepDecrease;
      if (step < kMinStep) {
        result.status = BoxQpStatus::kNoDescent;
        result.x = x;
        return result;
      }
      candidate = project<N>(x + step * direction, lower, upper);
    }
    x = candidate;
  }
  if (result.iterations == kMaxIterations) result.status = BoxQpStatus::kMaxIterations;
  result.x = x;
  // The factor must be the final free block's (the loop can stop before factoring it).
  if (result.status != BoxQpStatus::kNotPositiveDefinite) {
    refactor_if_stale<N>(H, result.free, &result);
    if (!result.factor.ok) result.status = BoxQpStatus::kNotPositiveDefinite;
  }
  return result;
}

}  // namespace has::engine
