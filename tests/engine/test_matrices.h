// Matrices for the factorisation tests (test_cholesky.cpp, test_free_block_cholesky.cpp).
#pragma once

#include <cmath>
#include <random>

#include <Eigen/Core>

namespace has::test {

// D M M' D + 1e-3 D^2 with M standard normal and D = diag(10^U(-6, 6)): positive
// definite, conditioning up to about 1e24 relative, so that every entry of a factor
// takes part in a comparison.
template <int N>
Eigen::Matrix<double, N, N> random_positive_definite(std::mt19937* rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> decade(-6.0, 6.0);
  Eigen::Matrix<double, N, N> M;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) M(i, j) = normal(*rng);
  Eigen::Matrix<double, N, 1> d;
  for (int i = 0; i < N; ++i) d[i] = std::pow(10.0, decade(*rng));
  const Eigen::Matrix<double, N, N> S = M * M.transpose() + 1e-3 * Eigen::Matrix<double, N, N>::Identity();
  return d.asDiagonal() * S * d.asDiagonal();
}

// A symmetric 3x3 whose pivot at `bad` (0, 1 or 2) is negative: H(bad, bad) is lowered
// past its Schur complement's pivot; the other leading blocks stay positive definite.
inline Eigen::Matrix3d negative_pivot_at(int bad) {
  Eigen::Matrix3d H;
  H << 4.0, 1.2, -0.6,
       1.2, 2.5, 0.3,
      -0.6, 0.3, 1.7;
  H(bad, bad) -= 5.0;
  return H;
}

}  // namespace has::test
