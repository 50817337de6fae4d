// engine/cholesky.h: the factor reproduces H, refuses what is not positive definite,
// and is Eigen::LLT's factor to the bit, which is what lets it replace LLT in the box
// QP without moving any plan. Random symmetric matrices with rows scaled over twelve
// decades, the identity-padded free blocks the QP factors, and indefinite ones.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Cholesky>

#include "engine/box_qp.h"
#include "engine/cholesky.h"
#include "test_matrices.h"

namespace has {
namespace {

template <int N>
using Square = Eigen::Matrix<double, N, N>;

template <int N>
void expect_matches_eigen_bit_for_bit(int trials, unsigned seed) {
  std::mt19937 rng(seed);
  for (int t = 0; t < trials; ++t) {
    Square<N> H = test::random_positive_definite<N>(&rng);
    if (t % 4 == 1) {  // a free block as the QP factors it: one row and column fixed
      engine::BoxMask<N> free{};
      for (int k = 0; k < N; ++k) free[k] = k != t % N;
      H = engine::restrict_to_free<N>(H, free);
    }
    engine::CholeskyFactor<N> ours;
    engine::cholesky<N>(H, &ours);
    const Eigen::LLT<Square<N>> eigen(H);
    ASSERT_EQ(ours.ok, eigen.info() == Eigen::Success) << "trial " << t;
    const Square<N> L = ours.L.template triangularView<Eigen::Lower>();
    const Square<N> expected = eigen.matrixLLT().template triangularView<Eigen::Lower>();
    for (int i = 0; i < N; ++i)
      for (int j = 0; j <= i; ++j)
        ASSERT_EQ(L(i, j), expected(i, j)) << "entry (" << i << ", " << j << "), trial " << t;
    // The solves multiply by these: each must be the reciprocal of its pivot.
    for (int i = 0; i < N; ++i) ASSERT_EQ(ours.inverse_diagonal[i], 1.0 / L(i, i)) << "pivot " << i;
    // And it is a factor: L L' = H to rounding, relative to the diagonal's scale.
    const Square<N> residual = L * L.transpose() - H;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j)
        ASSERT_LE(std::abs(residual(i, j)), 1e-12 * std::sqrt(H(i, i) * H(j, j)))
            << "entry (" << i << ", " << j << "), trial " << t;
  }
}

TEST(Cholesky, IsEigensLltFactorToTheBit) {
  expect_matches_eigen_bit_for_bit<2>(20000, 3);
  expect_matches_eigen_bit_for_bit<3>(100000, 5);  // the ankle's three controls
  expect_matches_eigen_bit_for_bit<4>(20000, 7);
}

// A matrix with one negative pivot in each position, and a semidefinite one (a zero
// pivot), are refused like Eigen refuses them; a single positive entry is its root.
TEST(Cholesky, RefusesWhatIsNotPositiveDefinite) {
  for (int bad = 0; bad < 3; ++bad) {
    const Square<3> H = test::negative_pivot_at(bad);
    engine::CholeskyFactor<3> f;
    engine::cholesky<3>(H, &f);
    EXPECT_FALSE(f.ok) << "negative pivot at " << bad;
    EXPECT_NE(Eigen::LLT<Square<3>>(H).info(), Eigen::Success);
  }
  Square<3> singular;
  singular << 1.0, 2.0, 0.0,
              2.0, 4.0, 0.0,
              0.0, 0.0, 3.0;
  engine::CholeskyFactor<3> f;
  engine::cholesky<3>(singular, &f);
  EXPECT_FALSE(f.ok);
  engine::CholeskyFactor<1> one;
  engine::cholesky<1>(Square<1>::Constant(6.25), &one);
  ASSERT_TRUE(one.ok);
  EXPECT_EQ(one.L(0, 0), 2.5);
}

}  // namespace
}  // namespace has
