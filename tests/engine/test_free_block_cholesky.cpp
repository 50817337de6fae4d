// engine/free_block_cholesky.h: the box QP's factor of a free block is cholesky() of
// the identity-padded block, entry for entry, whether it is made afresh or from a
// factor held for another free set (the shared columns kept). Every pair of free
// sets at N = 3 and 4, on random matrices scaled over twelve decades, and blocks that
// are not positive definite in each position.
#include <gtest/gtest.h>

#include <random>

#include "engine/box_qp.h"
#include "engine/cholesky.h"
#include "engine/free_block_cholesky.h"
#include "test_matrices.h"

namespace has {
namespace {

template <int N>
using Square = Eigen::Matrix<double, N, N>;
template <int N>
using Mask = engine::BoxMask<N>;

template <int N>
Mask<N> mask_of(int bits) {
  Mask<N> m{};
  for (int k = 0; k < N; ++k) m[k] = (bits >> k) & 1;
  return m;
}

// The lower triangle, the pivots' reciprocals and the verdict are cholesky()'s.
template <int N>
void expect_same_factor(const engine::CholeskyFactor<N>& ours, const engine::CholeskyFactor<N>& reference,
                        const std::string& where) {
  ASSERT_EQ(ours.ok, reference.ok) << where;
  if (!reference.ok) return;
  for (int i = 0; i < N; ++i) {
    ASSERT_EQ(ours.inverse_diagonal[i], reference.inverse_diagonal[i]) << "pivot " << i << ", " << where;
    for (int j = 0; j <= i; ++j) ASSERT_EQ(ours.L(i, j), reference.L(i, j)) << "(" << i << ", " << j << "), " << where;
  }
}

template <int N>
void expect_cholesky_of_padded_block(int trials, unsigned seed) {
  std::mt19937 rng(seed);
  for (int t = 0; t < trials; ++t) {
    const Square<N> H = test::random_positive_definite<N>(&rng);
    for (int free_bits = 0; free_bits < (1 << N); ++free_bits) {
      const Mask<N> free = mask_of<N>(free_bits);
      engine::CholeskyFactor<N> reference;
      engine::cholesky<N>(engine::restrict_to_free<N>(H, free), &reference);
      engine::CholeskyFactor<N> fresh;  // ok = false: nothing held
      engine::factor_free_block<N>(H, free, free, &fresh);
      expect_same_factor<N>(fresh, reference, "fresh, free " + std::to_string(free_bits));
      for (int held_bits = 0; held_bits < (1 << N); ++held_bits) {
        const Mask<N> held = mask_of<N>(held_bits);
        engine::CholeskyFactor<N> lent;
        engine::factor_free_block<N>(H, held, held, &lent);
        engine::factor_free_block<N>(H, free, held, &lent);
        expect_same_factor<N>(lent, reference,
                              "free " + std::to_string(free_bits) + " from " + std::to_string(held_bits));
      }
    }
  }
}

TEST(FreeBlockCholesky, IsCholeskyOfTheIdentityPaddedBlock) {
  expect_cholesky_of_padded_block<3>(3000, 11);  // the ankle's three controls
  expect_cholesky_of_padded_block<4>(500, 13);
}

// A block whose pivot at `bad` is negative is refused when `bad` is free, made and
// lent alike, and factored when `bad` is fixed (its row and column are the identity's).
TEST(FreeBlockCholesky, RefusesExactlyTheBlocksCholeskyRefuses) {
  for (int bad = 0; bad < 3; ++bad) {
    const Square<3> H = test::negative_pivot_at(bad);
    for (int free_bits = 0; free_bits < 8; ++free_bits) {
      const Mask<3> free = mask_of<3>(free_bits);
      engine::CholeskyFactor<3> reference;
      engine::cholesky<3>(engine::restrict_to_free<3>(H, free), &reference);
      EXPECT_EQ(reference.ok, !free[bad]) << "bad " << bad << ", free " << free_bits;
      engine::CholeskyFactor<3> fresh;
      engine::factor_free_block<3>(H, free, free, &fresh);
      expect_same_factor<3>(fresh, reference, "fresh, bad " + std::to_string(bad));
      for (int held_bits = 0; held_bits < 8; ++held_bits) {
        engine::CholeskyFactor<3> lent;
        engine::factor_free_block<3>(H, mask_of<3>(held_bits), mask_of<3>(held_bits), &lent);
        engine::factor_free_block<3>(H, free, mask_of<3>(held_bits), &lent);
        expect_same_factor<3>(lent, reference, "lent, bad " + std::to_string(bad));
      }
    }
  }
}

}  // namespace
}  // namespace has
