// A small box-constrained QP, minimise 0.5 x'Hx + g'x subject to lower <= x <= upper,
// by projected Newton (Bertsekas 1982, as used for control-limited DDP by Tassa,
// Mansard and Todorov 2014). MuJoCo 2.2.2 has no mju_boxQP, so it is written here,
// for N controls (fixed at compile time).
#pragma once

#include <array>
#include <type_traits>

#include <Eigen/Core>

#include "engine/cholesky.h"
#include "engine/free_block_cholesky.h"

namespace has::engine {

template <int N>
using BoxVector = Eigen::Matrix<double, N, 1>;
template <int N>
using BoxHessian = Eigen::Matrix<double, N, N>;
template <int N>
using BoxMask = std::array<bool, N>;

enum class BoxQpStatus {
  kConverged,          // projected gradient below tolerance, or every control clamped
  kNotPositiveDefinite,// the Hessian restricted to the free controls is not positive definite
  kMaxIterations,
  kNoDescent,          // the line search could not decrease the objective (numerically flat)
};

template <int N>
struct BoxQpResult {
  BoxVector<N> x = BoxVector<N>::Zero();
  BoxMask<N> free{};  // free[k]: x[k] is not held at a bound by the gradient
  BoxQpStatus status = BoxQpStatus::kConverged;
  int iterations = 0;  // projected-Newton iterations; 0 when the Newton point is inside
  // Cholesky factor of restrict_to_free(H, free), unless status is kNotPositiveDefinite:
  // the backward pass forms the feedback gains with it instead of factorising again.
  CholeskyFactor<N> factor;
  BoxMask<N> factor_free{};  // the free set `factor` belongs to (== free when valid)
};

// `warm` is the starting guess (projected into the box first). When the Newton point
// of the controls that are not pinned (lower == upper) lies inside the box it is
// returned at once, with one factorisation; otherwise projected Newton from `warm`.
template <int N>
BoxQpResult<N> solve_box_qp(const BoxHessian<N>& H, const std::type_identity_t<BoxVector<N>>& g,
                            const std::type_identity_t<BoxVector<N>>& lower,
                            const std::type_identity_t<BoxVector<N>>& upper,
                            const std::type_identity_t<BoxVector<N>>& warm);

// The Hessian with the rows and columns of fixed controls replaced by the identity's:
// solving with it gives the free block's solution and zeros on the fixed rows, which is
// how both the QP's Newton step and DDP's clamped feedback gains are formed.
template <int N>
BoxHessian<N> restrict_to_free(const BoxHessian<N>& H, const std::type_identity_t<BoxMask<N>>& free);

// Solves restrict_to_free(H, free) X = R in place with the QP's factor (L L'), by
// forward and back substitution a row at a time across all of R's columns (a
// fixed-size Eigen vector or matrix with N rows), multiplying by the factor's inverse
// pivots. Eigen's LLT::solve takes an out-of-line path per call: as the backward
// pass's gain solve it was a quarter of an MPC re-plan (docs/benchmarks.md).
template <int N, typename Rhs>
void solve_with_factor(const CholeskyFactor<N>& factor, Rhs* rhs);

}  // namespace has::engine

#include "engine/box_qp_impl.h"
