// RapidCheck generators for domain types: matrices, states and decimal literals.
// Values are generated as doubles (exactly representable in every reference scalar), so a
// property can hand the very same inputs to production and to the reference.
#ifndef IMSMC_TESTS_SUPPORT_GENERATORS_HPP
#define IMSMC_TESTS_SUPPORT_GENERATORS_HPP

#include <rapidcheck.h>

#include <Eigen/Core>
#include <cmath>
#include <utility>

namespace imsmc::test {

/// `gen` at RapidCheck's nominal size: values spread over the whole range from the first case
/// on, not crowded at the small end (RapidCheck scales ranges by the size parameter).
template <typename G>
auto full_range(G gen) {
  return rc::gen::resize(rc::kNominalSize, std::move(gen));
}

/// A double uniformly spread in [lo, hi] on a grid of 2^-20 of the range (exact in binary).
inline rc::Gen<double> gen_real(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange<int>(0, (1 << 20) + 1), [lo, hi](int k) {
    return lo + (hi - lo) * std::ldexp(static_cast<double>(k), -20);
  });
}

/// A double whose magnitude spans decades: sign * m * 10^e, m in [1, 10), e in [emin, emax].
inline rc::Gen<double> gen_log_real(int emin, int emax) {
  return rc::gen::apply(
      [](bool negative, double m, int e) { return (negative ? -1.0 : 1.0) * m * std::pow(10.0, e); },
      rc::gen::arbitrary<bool>(), gen_real(1.0, 10.0), rc::gen::inRange(emin, emax + 1));
}

/// An r x c matrix of doubles in [lo, hi].
inline rc::Gen<Eigen::MatrixXd> gen_matrix(int rows, int cols, double lo, double hi) {
  return rc::gen::map(rc::gen::container<std::vector<double>>(static_cast<std::size_t>(rows * cols),
                                                               gen_real(lo, hi)),
                      [rows, cols](const std::vector<double>& v) {
                        Eigen::MatrixXd M(rows, cols);
                        for (int i = 0; i < rows; ++i)
                          for (int j = 0; j < cols; ++j) M(i, j) = v[static_cast<std::size_t>(i * cols + j)];
                        return M;
                      });
}

/// A symmetric positive definite n x n matrix: L L^T + shift I with L in [-1, 1].
inline rc::Gen<Eigen::MatrixXd> gen_spd(int n, double shift = 0.1) {
  return rc::gen::map(gen_matrix(n, n, -1.0, 1.0), [n, shift](const Eigen::MatrixXd& L) {
    Eigen::MatrixXd S = L * L.transpose() + shift * Eigen::MatrixXd::Identity(n, n);
    return Eigen::MatrixXd(0.5 * (S + S.transpose()));  // exactly symmetric
  });
}

/// A state vector of dimension n with entries in [lo, hi].
inline rc::Gen<Eigen::VectorXd> gen_state(int n, double lo, double hi) {
  return rc::gen::map(gen_matrix(n, 1, lo, hi), [](const Eigen::MatrixXd& m) { return Eigen::VectorXd(m); });
}

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_SUPPORT_GENERATORS_HPP
