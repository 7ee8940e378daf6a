// The rigorous enclosure of exp(A Ts) behind the re-derived bound rho of the discrete
// certificate, against closed forms: a nilpotent A (exp(A Ts) = I + A Ts exactly) and a
// diagonal A (entries exp(-a Ts), enclosed independently by the scalar exp_neg_enclosure).
#include <gtest/gtest.h>

#include "imsmc/proofs/matrix_exp.hpp"
#include "imsmc/proofs/obligations.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::proofs {
namespace {

const Rational kTiny = Rational(1) / Rational(BigInt(1) << 200);

TEST(MatrixExp, NilpotentPlantHasAnExactExponential) {
  const Matrix A{{0, 1}, {0, 0}};
  const Rational Ts(1, 100);
  const Matrix exact{{1, Ts}, {0, 1}};
  const Rational rho = phi_gap_bound(A, Ts, exact);
  EXPECT_GT(rho, 0);
  EXPECT_LT(rho, kTiny);
  Matrix off = exact;
  const Rational d(3, 1000000);
  off(0, 1) += d;  // the Frobenius norm of the difference is d
  const Rational rho_off = phi_gap_bound(A, Ts, off);
  EXPECT_GE(rho_off, d);
  EXPECT_LT(rho_off, d + kTiny + d / Rational(BigInt(1) << 50));
}

TEST(MatrixExp, DiagonalEntriesAgreeWithTheScalarEnclosure) {
  const Matrix A{{Rational(-1, 10), 0}, {0, -3}};
  const Rational Ts(1, 2);
  const MatrixEnclosure e = exp_enclosure(Ts * A, "Ts");
  for (std::size_t i = 0; i < 2; ++i) {
    const Enclosure s = exp_neg_enclosure(-Ts * A(i, i));
    // Both enclose the same number: the intervals intersect, and both are narrow.
    EXPECT_LE(e.center(i, i) - e.radius, s.upper);
    EXPECT_GE(e.center(i, i) + e.radius, s.lower);
    EXPECT_LT(e.radius, kTiny);
  }
  EXPECT_LE(abs(e.center(0, 1)), e.radius);
}

TEST(MatrixExp, LargeArgumentsAreRejectedBeforeAnyWork) {
  const Matrix A{{0, 1}, {0, -1000}};
  try {
    (void)phi_gap_bound(A, Rational(1, 100), Matrix::identity(2), "inputs.Ts");
    FAIL() << "||A Ts|| = 10 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "inputs.Ts");
    EXPECT_EQ(e.code(), "out_of_range");
  }
}

}  // namespace
}  // namespace imsmc::proofs
