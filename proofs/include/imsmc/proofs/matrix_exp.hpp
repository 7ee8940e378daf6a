// Rigorous rational enclosure of a small matrix exponential, so that a certificate's bound
// rho >= ||Phi_exact - Phi_deployed||_2 on the ZOH model of paper 1 eq. (41) is re-derived by
// the checker from A, Ts and the deployed Phi instead of being trusted.
#ifndef IMSMC_PROOFS_MATRIX_EXP_HPP
#define IMSMC_PROOFS_MATRIX_EXP_HPP

#include <string>

#include "imsmc/proofs/rational.hpp"

namespace imsmc::proofs {

/// Largest ||A Ts||_inf accepted (the Taylor series then converges in < 100 terms).
inline constexpr int kMaxExpArgumentNorm = 4;

/// |exp(M)_ij - center_ij| <= radius for every entry.
struct MatrixEnclosure {
  Matrix center;   ///< dyadic entries (grid 2^-256)
  Rational radius;  ///< > 0
};

/// Taylor polynomial sum_{k<=N} M^k/k! with every term rounded to nearest on the grid 2^-256;
/// the radius adds the propagated rounding errors (row-sum norm, submultiplicative) and the
/// tail bound ||M||^(N+1)/(N+1)! / (1 - ||M||/(N+2)).
/// @throws InputError("out_of_range", field, ...) when M is not square or ||M||_inf > 4.
MatrixEnclosure exp_enclosure(const Matrix& M, const std::string& field);

/// rho >= ||exp(A Ts) - Phi||_2: an upper bound of the Frobenius norm of the difference,
/// sqrt(sum_ij (|Phi_ij - center_ij| + radius)^2), rounded up. Always > 0.
/// @throws InputError naming `field` for shapes that do not match or ||A Ts||_inf > 4.
Rational phi_gap_bound(const Matrix& A, const Rational& Ts, const Matrix& Phi,
                       const std::string& field = "Ts");

}  // namespace imsmc::proofs

#endif  // IMSMC_PROOFS_MATRIX_EXP_HPP
