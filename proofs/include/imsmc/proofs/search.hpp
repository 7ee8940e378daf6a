// Untrusted searches that propose witnesses to the kernel (kernel.hpp): S-lemma multipliers and
// counterexample states. They compute in long double and may be wrong, slow to converge or
// miss; nothing they return is believed until the kernel has checked it exactly.
#ifndef IMSMC_PROOFS_SEARCH_HPP
#define IMSMC_PROOFS_SEARCH_HPP

#include <cstddef>
#include <vector>

#include "imsmc/proofs/rational.hpp"

namespace imsmc::proofs::search {

/// Candidate multipliers tau >= 0 for "M - tau H <= 0" (H = S^T S - Delta), best first: the
/// minimiser of the convex function tau -> lambda_max(M - tau H) on [0, inf) found by
/// bracketing and golden-section search, plus a few rational neighbours of it (short binary
/// fractions, then the exact double), since any tau in the feasible interval will do.
/// Preconditions: M, H symmetric n x n.
std::vector<Rational> propose_multipliers(const Matrix& M, const Matrix& H);

/// Candidate states x (rational, from doubles) with x^T H x <= 0 and x^T M x > 0, most violating
/// first: eigenvectors of M - tau H (at the minimiser tau* of lambda_max and a grid of tau), a
/// deterministic sample of directions (an angle grid in 2-D, a fixed-seed sphere sample
/// otherwise), and each of these moved along H's most negative eigenvector to just past the
/// cone's boundary (thin cones); only points strictly inside the cone are kept. `limit`
/// bounds the number returned.
std::vector<Vector> propose_cone_counterexamples(const Matrix& M, const Matrix& H,
                                                 std::size_t limit = 32);

/// Smallest c >= 0 (approximately, long double) with c W + N > 0, i.e. max(0, -lambda_min(N, W))
/// for W > 0: the generalized eigenvalue problem N v = lambda W v. Used to propose K0 in (40).
long double smallest_shift(const Matrix& N, const Matrix& W);

}  // namespace imsmc::proofs::search

#endif  // IMSMC_PROOFS_SEARCH_HPP
