// The Cholesky factor H = L L' of a small symmetric matrix, fixed size, inline.
// Eigen's LLT takes an out-of-line path for each 3x3 (and first sums the matrix's
// columns for a condition estimate no one reads): it was an eighth of the backward
// pass (docs/benchmarks.md). This is Eigen 3.4's unblocked algorithm, the same
// operations in the same order, so the factor is Eigen's to the bit
// (tests/engine/test_cholesky.cpp checks that against Eigen::LLT). It also keeps the
// pivots' reciprocals, so that the solves with it multiply instead of divide.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace has::engine {

template <int N>
struct CholeskyFactor {
  Eigen::Matrix<double, N, N> L;  // the factor in the lower triangle (solves read no more)
  Eigen::Matrix<double, N, 1> inverse_diagonal;  // 1 / L_kk, for solves that multiply
  bool ok = false;                // false: H is not positive definite (L is partial)
};

// Right-looking column by column: L_kk = sqrt(H_kk - sum_j L_kj^2), then the column
// below it, (H_ik - sum_j L_ij L_kj) / L_kk, with j < k in increasing order.
template <int N>
void cholesky(const Eigen::Matrix<double, N, N>& H, CholeskyFactor<N>* factor) {
  Eigen::Matrix<double, N, N>& L = factor->L;
  L = H;
  factor->ok = false;
  for (int k = 0; k < N; ++k) {
    double x = L(k, k);
    if (k > 0) {
      double squares = L(k, 0) * L(k, 0);
      for (int j = 1; j < k; ++j) squares += L(k, j) * L(k, j);
      x -= squares;
    }
    if (x <= 0.0) return;  // as Eigen: a NaN passes, and the solve then shows it
    L(k, k) = x = std::sqrt(x);
    factor->inverse_diagonal[k] = 1.0 / x;
    for (int i = k + 1; i < N; ++i) {
      if (k > 0) {
        double dot = L(i, 0) * L(k, 0);
        for (int j = 1; j < k; ++j) dot += L(i, j) * L(k, j);
        L(i, k) -= dot;
      }
      L(i, k) /= x;
    }
  }
  factor->ok = true;
}

}  // namespace has::engine
