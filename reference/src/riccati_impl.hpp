// Template bodies of riccati.hpp, included once per scalar by riccati.cc, riccati_mp50.cc and
// riccati_mpdyn.cc (one multiprecision scalar per translation unit keeps g++ memory in bounds).
#ifndef IMSMC_REFERENCE_SRC_RICCATI_IMPL_HPP
#define IMSMC_REFERENCE_SRC_RICCATI_IMPL_HPP

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <string>
#include <vector>

#include "imsmc/reference/errors.hpp"
#include "matrix_norms.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/riccati.hpp"
#include "imsmc/reference/specs.hpp"

namespace imsmc::reference {
namespace internal {

// Iteration caps. The scaled sign iteration and SDA converge quadratically: ~10-30 steps in
// practice; hitting the cap means the spectrum is (numerically) on the stability boundary.
inline constexpr int kMaxSignIterations = 100;
inline constexpr int kMaxDoublingIterations = 100;
inline constexpr int kMaxNewtonSteps = 12;

template <typename T>
bool all_finite(const Mat<T>& X) {
  using std::isfinite;
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    for (Eigen::Index j = 0; j < X.cols(); ++j)
      if (!isfinite(X(i, j))) return false;
  return true;
}

template <typename T>
void symmetrize(Mat<T>& X) {
  const Mat<T> Xt = X.transpose();
  X = (X + Xt) / T(2);
}

template <typename T>
bool is_positive_definite(const Mat<T>& X) {
  if (!all_finite(X)) return false;
  Eigen::LLT<Mat<T>> llt(X);
  if (llt.info() != Eigen::Success) return false;
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    if (!(llt.matrixLLT()(i, i) > 0)) return false;
  return true;
}

/// Solves op(E) = rhs for symmetric E, op linear and mapping symmetric matrices to symmetric
/// ones, by LU on the n(n+1)/2 unknowns E(k, l), k <= l. `image(k, l, out)` writes
/// op(e_k e_l^T + e_l e_k^T) (op(e_k e_k^T) when k == l) into out. Returns false if the result
/// is not finite (singular operator).
template <typename T, typename Image>
bool solve_symmetric_operator(Eigen::Index n, const Image& image, const Mat<T>& rhs, Mat<T>& E) {
  const Eigen::Index m = n * (n + 1) / 2;
  Mat<T> M(m, m);
  Vec<T> b(m);
  Mat<T> out(n, n);
  Eigen::Index col = 0;
  for (Eigen::Index k = 0; k < n; ++k) {
    for (Eigen::Index l = k; l < n; ++l, ++col) {
      image(k, l, out);
      Eigen::Index row = 0;
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = i; j < n; ++j, ++row) M(row, col) = out(i, j);
    }
  }
  Eigen::Index row = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i; j < n; ++j, ++row) b(row) = rhs(i, j);
  const Vec<T> x = Eigen::PartialPivLU<Mat<T>>(M).solve(b);
  E.resize(n, n);
  row = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i; j < n; ++j, ++row) E(i, j) = E(j, i) = x(row);
  return all_finite(E);
}

/// Lyapunov: Ac^T E + E Ac = rhs.
template <typename T>
bool solve_lyapunov(const Mat<T>& Ac, const Mat<T>& rhs, Mat<T>& E) {
  auto image = [&Ac](Eigen::Index k, Eigen::Index l, Mat<T>& out) {
    // op(e_k e_l^T) = Ac^T e_k e_l^T + e_k e_l^T Ac: column l gets row k of Ac, row k gets row l.
    out.setZero();
    out.col(l) += Ac.row(k).transpose();
    out.row(k) += Ac.row(l);
    if (k != l) {
      out.col(k) += Ac.row(l).transpose();
      out.row(l) += Ac.row(k);
    }
  };
  return solve_symmetric_operator<T>(Ac.rows(), image, rhs, E);
}

/// Stein: Ac^T E Ac - E = rhs.
template <typename T>
bool solve_stein(const Mat<T>& Ac, const Mat<T>& rhs, Mat<T>& E) {
  auto image = [&Ac](Eigen::Index k, Eigen::Index l, Mat<T>& out) {
    // op(e_k e_l^T) = (row k of Ac)^T (row l of Ac) - e_k e_l^T.
    out.noalias() = Ac.row(k).transpose() * Ac.row(l);
    out(k, l) -= T(1);
    if (k != l) {
      out.noalias() += Ac.row(l).transpose() * Ac.row(k);
      out(l, k) -= T(1);
    }
  };
  return solve_symmetric_operator<T>(Ac.rows(), image, rhs, E);
}

template <typename T>
struct CareDefect {
  Mat<T> R;  ///< A^T P + P A - P B B^T P + Q
  T relative;
};

template <typename T>
CareDefect<T> care_defect(const Mat<T>& A, const Mat<T>& B, const Mat<T>& Q, const Mat<T>& P) {
  const Mat<T> AtP = A.transpose() * P;
  const Mat<T> PA = P * A;
  const Mat<T> PB = P * B;
  const Mat<T> PBBP = PB * PB.transpose();
  CareDefect<T> d;
  d.R = AtP + PA - PBBP + Q;
  symmetrize(d.R);
  const T scale = AtP.norm() + PA.norm() + PBBP.norm() + Q.norm();
  d.relative = d.R.norm() / scale;
  return d;
}

template <typename T>
struct DareDefect {
  Mat<T> R;  ///< Q + Phi^T P Phi - Phi^T P Gamma (I + Gamma^T P Gamma)^{-1} Gamma^T P Phi - P
  Mat<T> K;  ///< (I + Gamma^T P Gamma)^{-1} Gamma^T P Phi (the LQR gain)
  T relative;
};

template <typename T>
DareDefect<T> dare_defect(const Mat<T>& Phi, const Mat<T>& Gamma, const Mat<T>& Q, const Mat<T>& P) {
  const Eigen::Index m = Gamma.cols();
  const Mat<T> PPhi = P * Phi;
  const Mat<T> GtPPhi = Gamma.transpose() * PPhi;
  const Mat<T> S = Mat<T>::Identity(m, m) + Gamma.transpose() * (P * Gamma);
  DareDefect<T> d;
  d.K = Eigen::PartialPivLU<Mat<T>>(S).solve(GtPPhi);
  const Mat<T> quadratic = Phi.transpose() * PPhi;
  const Mat<T> correction = GtPPhi.transpose() * d.K;
  d.R = Q + quadratic - correction - P;
  symmetrize(d.R);
  const T scale = Q.norm() + quadratic.norm() + correction.norm() + P.norm();
  d.relative = d.R.norm() / scale;
  return d;
}

/// Newton iteration with determinant scaling for sign(Z) (Byers 1987; Higham, Functions of
/// Matrices, alg. 5.14). Returns false if Z is singular or the iteration does not settle.
template <typename T>
bool matrix_sign(Mat<T> Z, Mat<T>& sign) {
  using std::abs;
  using std::exp;
  using std::log;
  using std::sqrt;
  const Eigen::Index N = Z.rows();
  // Quadratic convergence: once the step is below sqrt(u), one more step is at the u level.
  const T tolerance = sqrt(unit_roundoff<T>());
  bool scale = true;
  bool last = false;
  for (int it = 0; it < kMaxSignIterations; ++it) {
    Eigen::PartialPivLU<Mat<T>> lu(Z);
    T log_abs_det(0);
    for (Eigen::Index i = 0; i < N; ++i) {
      const T pivot = abs(lu.matrixLU()(i, i));
      if (!(pivot > 0)) return false;
      log_abs_det += log(pivot);
    }
    const Mat<T> Zinv = lu.inverse();
    const T mu = scale ? T(exp(-log_abs_det / T(N))) : T(1);  // |det(mu Z)| = 1
    Mat<T> next = (mu * Z + Zinv / mu) / T(2);
    if (!all_finite(next)) return false;
    const T change = norm1<T>(next - Z) / norm1<T>(next);
    Z = std::move(next);
    if (last) {
      sign = std::move(Z);
      return true;
    }
    if (change < T(1) / T(100)) scale = false;  // scaling only helps far from convergence
    if (change <= tolerance) last = true;
  }
  return false;
}

template <typename T>
Mat<T> newton_kleinman(const Mat<T>& A, const Mat<T>& B, const Mat<T>& Q, Mat<T> X) {
  Mat<T> best = X;
  CareDefect<T> d = care_defect(A, B, Q, X);
  T best_residual = d.relative;
  const T floor = unit_roundoff<T>();
  for (int step = 0; step < kMaxNewtonSteps && best_residual > floor; ++step) {
    // Defect correction: R(X + E) = R(X) + Ac^T E + E Ac - E B B^T E with Ac = A - B B^T X.
    const Mat<T> Ac = A - B * (B.transpose() * X);
    Mat<T> E;
    if (!solve_lyapunov<T>(Ac, -d.R, E)) break;
    X += E;
    symmetrize(X);
    d = care_defect(A, B, Q, X);
    if (!(d.relative < best_residual)) break;
    const bool stalled = !(d.relative < best_residual / T(2));
    best = X;
    best_residual = d.relative;
    if (stalled) break;  // at the rounding floor of the residual evaluation
  }
  return best;
}

template <typename T>
Mat<T> hewer(const Mat<T>& Phi, const Mat<T>& Gamma, const Mat<T>& Q, Mat<T> X) {
  Mat<T> best = X;
  DareDefect<T> d = dare_defect(Phi, Gamma, Q, X);
  T best_residual = d.relative;
  const T floor = unit_roundoff<T>();
  for (int step = 0; step < kMaxNewtonSteps && best_residual > floor; ++step) {
    // Newton on the DARE: its derivative at X is E -> Ac^T E Ac - E, Ac = Phi - Gamma K(X).
    const Mat<T> Ac = Phi - Gamma * d.K;
    Mat<T> E;
    if (!solve_stein<T>(Ac, -d.R, E)) break;
    X += E;
    symmetrize(X);
    d = dare_defect(Phi, Gamma, Q, X);
    if (!(d.relative < best_residual)) break;
    const bool stalled = !(d.relative < best_residual / T(2));
    best = X;
    best_residual = d.relative;
    if (stalled) break;
  }
  return best;
}

/// Refuses Riccati data whose scales the working precision cannot resolve. Both iterations work
/// on products of G = B B^T (CARE) or Gamma Gamma^T (DARE) with Q (the Hamiltonian, I + G H), so
/// the solution's small entries carry absolute errors of about kappa u, kappa = ||G||_1 ||Q||_1.
/// Without this check a spec such as B = [1e30; 182.655] at 50 digits is reported as "not
/// stabilisable" though it is controllable (docs/testing.md, "What was found"). Measured at 50,
/// 100 and 200 digits, the DARE designs up to kappa u ~ 60 and breaks down from ~6e3 (the CARE
/// much later); the limit kappa u <= 1e-2 stays more than three orders below the largest value
/// that designs, and every accepted design still passes its residual check.
template <typename T>
void check_riccati_scale(const Mat<T>& B, const Mat<T>& Q, const std::string& b_name) {
  const T kappa = norm1<T>(B * B.transpose()) * norm1<T>(Q);
  const T u = unit_roundoff<T>();
  if (kappa * u <= T(1e-2)) return;
  using std::ceil;
  using std::log10;
  const long digits_needed = static_cast<long>(static_cast<double>(ceil(log10(kappa) + T(2.5))));
  throw InputError("precision_insufficient", b_name,
                   "the Riccati data spans too many orders of magnitude for the working precision (" +
                       std::to_string(working_digits<T>()) + " digits): ||" + b_name + " " + b_name +
                       "^T||_1 ||Q||_1 = " + to_decimal(kappa, 3) + " needs at least " +
                       std::to_string(digits_needed) +
                       " decimal digits; rescale the model's units or raise the precision");
}

template <typename T>
void check_riccati_inputs(const Mat<T>& A, const Mat<T>& B, const Mat<T>& Q, const std::string& a_name,
                          const std::string& b_name) {
  check_finite(A, a_name);
  check_square(A, a_name);
  check_finite(B, b_name);
  check_rows(B, A.rows(), b_name);
  check_finite(Q, "Q");
  check_square(Q, "Q");
  check_rows(Q, A.rows(), "Q");
  check_spd(Q, "Q");
  check_riccati_scale(B, Q, b_name);
}

}  // namespace internal

template <typename T>
T care_residual(const Mat<T>& A, const Mat<T>& B, const Mat<T>& Q, const Mat<T>& P) {
  return internal::care_defect(A, B, Q, P).relative;
}

template <typename T>
T dare_residual(const Mat<T>& Phi, const Mat<T>& Gamma, const Mat<T>& Q, const Mat<T>& P) {
  return internal::dare_defect(Phi, Gamma, Q, P).relative;
}

template <typename T>
RiccatiSolution<T> care(const Mat<T>& A, const Mat<T>& B, const Mat<T>& Q) {
  using namespace internal;
  check_riccati_inputs(A, B, Q, "A", "B");
  const Eigen::Index n = A.rows();
  Mat<T> H(2 * n, 2 * n);
  H.topLeftCorner(n, n) = A;
  H.topRightCorner(n, n) = -(B * B.transpose());
  H.bottomLeftCorner(n, n) = -Q;
  H.bottomRightCorner(n, n) = -A.transpose();
  Mat<T> W;
  if (!matrix_sign<T>(H, W)) {
    throw InputError("hamiltonian_imaginary_axis", "A",
                     "the Hamiltonian matrix has eigenvalues on (or numerically at) the imaginary "
                     "axis: (A, B) has an uncontrollable mode there; no stabilising solution");
  }
  // Stable invariant subspace [I; P] = kernel of sign(H) + I:
  // [W12; W22 + I] P = -[W11 + I; W21], solved in the least-squares sense.
  Mat<T> lhs(2 * n, n), rhs(2 * n, n);
  const Mat<T> I = Mat<T>::Identity(n, n);
  lhs.topRows(n) = W.topRightCorner(n, n);
  lhs.bottomRows(n) = W.bottomRightCorner(n, n) + I;
  rhs.topRows(n) = -(W.topLeftCorner(n, n) + I);
  rhs.bottomRows(n) = -W.bottomLeftCorner(n, n);
  Mat<T> P = Eigen::HouseholderQR<Mat<T>>(lhs).solve(rhs);
  symmetrize(P);
  RiccatiSolution<T> out;
  if (all_finite(P)) P = newton_kleinman(A, B, Q, std::move(P));
  const CareDefect<T> d = all_finite(P) ? care_defect(A, B, Q, P) : CareDefect<T>{};
  if (!all_finite(P) || !is_positive_definite(P) || !is_positive_definite<T>(Q - d.R)) {
    throw InputError("not_stabilisable", "B",
                     "(A, B) is not stabilisable: the CARE has no positive definite stabilising "
                     "solution");
  }
  using std::sqrt;
  if (!(d.relative <= sqrt(unit_roundoff<T>()))) {
    throw NumericalError("CARE refinement stalled at relative residual " + to_decimal(d.relative, 6));
  }
  out.P = std::move(P);
  out.residual = d.relative;
  return out;
}

template <typename T>
RiccatiSolution<T> dare(const Mat<T>& Phi, const Mat<T>& Gamma, const Mat<T>& Q) {
  using namespace internal;
  check_riccati_inputs(Phi, Gamma, Q, "Phi", "Gamma");
  const Eigen::Index n = Phi.rows();
  const Mat<T> I = Mat<T>::Identity(n, n);
  // Structure-preserving doubling (Chu, Fan, Lin 2005) for X = Phi^T X (I + G X)^{-1} Phi + Q,
  // G = Gamma Gamma^T, which is (47) by the matrix inversion lemma. H_k -> P quadratically.
  Mat<T> Ak = Phi;
  Mat<T> Gk = Gamma * Gamma.transpose();
  Mat<T> Hk = Q;
  using std::sqrt;
  const T tolerance = sqrt(unit_roundoff<T>());
  bool converged = false;
  bool last = false;
  for (int it = 0; it < kMaxDoublingIterations; ++it) {
    Eigen::PartialPivLU<Mat<T>> lu(I + Gk * Hk);  // I + G H is nonsingular for G, H >= 0
    const Mat<T> Y1 = lu.solve(Ak);
    const Mat<T> Y2 = lu.solve(Gk);
    Mat<T> Hn = Hk + Ak.transpose() * (Hk * Y1);
    Mat<T> Gn = Gk + Ak * (Y2 * Ak.transpose());
    Ak = Ak * Y1;
    symmetrize(Hn);
    symmetrize(Gn);
    if (!all_finite(Hn) || !all_finite(Gn) || !all_finite(Ak)) {
      throw InputError("not_stabilisable", "Gamma",
                       "(Phi, Gamma) is not stabilisable: the doubling iteration diverges");
    }
    const T change = norm1<T>(Hn - Hk) / norm1<T>(Hn);
    Hk = std::move(Hn);
    Gk = std::move(Gn);
    if (last) {
      converged = true;
      break;
    }
    if (change <= tolerance) last = true;
  }
  if (!converged) {
    throw InputError("symplectic_unit_circle", "Phi",
                     "the symplectic pencil has eigenvalues on (or numerically at) the unit circle: "
                     "(Phi, Gamma) has an uncontrollable mode there; no stabilising solution");
  }
  Mat<T> P = hewer(Phi, Gamma, Q, std::move(Hk));
  const DareDefect<T> d = dare_defect(Phi, Gamma, Q, P);
  if (!is_positive_definite(P) || !is_positive_definite<T>(Q - d.R)) {
    throw InputError("not_stabilisable", "Gamma",
                     "(Phi, Gamma) is not stabilisable: the DARE has no positive definite "
                     "stabilising solution");
  }
  if (!(d.relative <= tolerance)) {
    throw NumericalError("DARE refinement stalled at relative residual " + to_decimal(d.relative, 6));
  }
  RiccatiSolution<T> out;
  out.P = std::move(P);
  out.residual = d.relative;
  return out;
}

#define IMSMC_RICCATI_INSTANTIATE(T)                                                            \
  template RiccatiSolution<T> care<T>(const Mat<T>&, const Mat<T>&, const Mat<T>&);             \
  template RiccatiSolution<T> dare<T>(const Mat<T>&, const Mat<T>&, const Mat<T>&);             \
  template T care_residual<T>(const Mat<T>&, const Mat<T>&, const Mat<T>&, const Mat<T>&);      \
  template T dare_residual<T>(const Mat<T>&, const Mat<T>&, const Mat<T>&, const Mat<T>&);

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_SRC_RICCATI_IMPL_HPP
