// The box QP's factorisation: the Cholesky factor of restrict_to_free(H, free) (the
// fixed controls' rows and columns replaced by the identity's), with the work of
// cholesky() on that matrix cut to what the free controls need. In the backward pass
// most QPs end with a control on its bound, so each knot factors a free block twice:
// for the Newton point, then for projected Newton's free set (docs/benchmarks.md).
//  - A fixed control's column is the identity's: no root, no division.
//  - The zeros of fixed controls are left out of the sums. Adding zero is exact, so
//    every entry is cholesky()'s (at most a zero's sign differs).
//  - A factor held for another free set of the same H lends its columns before the
//    first control whose state differs, on the rows whose state is the same: those
//    entries are computed from the same numbers in the same order.
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Core>

#include "engine/cholesky.h"

namespace has::engine {

// L(i, k) of the free block for a free column k below its pivot, or the pivot itself
// (i == k, before its root): H(i, k) minus the free columns' products before k.
template <int N>
double free_block_entry(const Eigen::Matrix<double, N, N>& H, const std::array<bool, N>& free,
                        const Eigen::Matrix<double, N, N>& L, int i, int k) {
  double value = H(i, k);
  bool any = false;
  double sum = 0.0;
  for (int j = 0; j < k; ++j) {
    if (!free[j]) continue;
    sum = any ? sum + L(i, j) * L(k, j) : L(i, j) * L(k, j);
    any = true;
  }
  return any ? value - sum : value;
}

// Writes the factor of restrict_to_free(H, free) into *factor (its lower triangle; the
// upper one is not read). If factor->ok on entry, *factor is taken to hold the factor
// for held_free, and the columns they share are kept.
template <int N>
void factor_free_block(const Eigen::Matrix<double, N, N>& H, const std::array<bool, N>& free,
                       const std::array<bool, N>& held_free, CholeskyFactor<N>* factor) {
  Eigen::Matrix<double, N, N>& L = factor->L;
  int shared = 0;  // columns before the first control whose state differs
  if (factor->ok) {
    while (shared < N && free[shared] == held_free[shared]) ++shared;
  }
  factor->ok = false;
  for (int k = 0; k < N; ++k) {
    const bool kept = k < shared;
    if (!free[k]) {  // the identity's column
      L(k, k) = 1.0;
      factor->inverse_diagonal[k] = 1.0;
      for (int i = k + 1; i < N; ++i) L(i, k) = 0.0;
      continue;
    }
    if (!kept) {
      double x = free_block_entry<N>(H, free, L, k, k);
      if (x <= 0.0) return;  // as cholesky(): a NaN passes, and the solve then shows it
      L(k, k) = x = std::sqrt(x);
      factor->inverse_diagonal[k] = 1.0 / x;
    }
    for (int i = k + 1; i < N; ++i) {
      if (!free[i]) {
        L(i, k) = 0.0;
      } else if (!kept || !held_free[i]) {
        L(i, k) = free_block_entry<N>(H, free, L, i, k) / L(k, k);
      }
    }
  }
  factor->ok = true;
}

}  // namespace has::engine
