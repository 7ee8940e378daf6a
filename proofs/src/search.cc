// Untrusted witness searches in long double; see search.hpp. Nothing here is a proof.
#include "imsmc/proofs/search.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

// Eigen code lives outside imsmc::proofs so that no proofs operator is ever a candidate.
namespace imsmc_proofs_search_detail {

using LMat = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using LVec = Eigen::Matrix<long double, Eigen::Dynamic, 1>;

long double lambda_max(const LMat& X) {
  return Eigen::SelfAdjointEigenSolver<LMat>(X, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
}

// argmin over tau >= 0 of lambda_max(M - tau H), a convex function of tau.
long double minimise_lambda_max(const LMat& M, const LMat& H) {
  auto f = [&](long double tau) { return lambda_max(M - tau * H); };
  long double hi = 1;
  // Bracket: grow until f stops decreasing (or give up at a huge tau).
  while (hi < 1e30L && f(2 * hi) < f(hi)) hi *= 2;
  long double lo = 0;
  hi *= 2;
  const long double phi = (std::sqrt(5.0L) - 1) / 2;
  long double a = hi - phi * (hi - lo), b = lo + phi * (hi - lo);
  long double fa = f(a), fb = f(b);
  for (int it = 0; it < 200 && hi - lo > 1e-18L * (1 + hi); ++it) {
    if (fa < fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - phi * (hi - lo);
      fa = f(a);
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + phi * (hi - lo);
      fb = f(b);
    }
  }
  const long double mid = (lo + hi) / 2;
  return f(0) <= f(mid) ? 0 : mid;
}

std::vector<LVec> eigenvectors(const LMat& X) {
  Eigen::SelfAdjointEigenSolver<LMat> es(X);
  std::vector<LVec> out;
  for (Eigen::Index j = es.eigenvalues().size(); j-- > 0;) out.push_back(es.eigenvectors().col(j));
  return out;
}

std::vector<LVec> directions(Eigen::Index n) {
  std::vector<LVec> out;
  if (n == 2) {
    const int steps = 7200;  // 0.025 degree grid on the half circle
    for (int k = 0; k < steps; ++k) {
      const long double t = 3.14159265358979323846264338327950288L * k / steps;
      LVec v(2);
      v << std::cos(t), std::sin(t);
      out.push_back(v);
    }
  } else {
    std::mt19937_64 rng(20261212);
    std::normal_distribution<double> normal;
    for (int k = 0; k < 4000; ++k) {
      LVec v(n);
      for (Eigen::Index i = 0; i < n; ++i) v(i) = normal(rng);
      out.push_back(v / v.norm());
    }
  }
  return out;
}

long double smallest_generalized(const LMat& N, const LMat& W) {
  const Eigen::LLT<LMat> llt(W);
  const LMat Linv = llt.matrixL().solve(LMat::Identity(W.rows(), W.cols()));
  const LMat C = Linv * N * Linv.transpose();
  return Eigen::SelfAdjointEigenSolver<LMat>(0.5L * (C + C.transpose()), Eigen::EigenvaluesOnly)
      .eigenvalues()
      .minCoeff();
}

}  // namespace imsmc_proofs_search_detail

namespace imsmc::proofs::search {
namespace {

namespace detail = ::imsmc_proofs_search_detail;

detail::LMat to_long_double(const Matrix& M) {
  detail::LMat X(static_cast<Eigen::Index>(M.rows()), static_cast<Eigen::Index>(M.cols()));
  for (std::size_t i = 0; i < M.rows(); ++i)
    for (std::size_t j = 0; j < M.cols(); ++j)
      X(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          proofs::to_long_double(M(i, j));
  return X;
}

Vector to_rational(const detail::LVec& v) {
  Vector x;
  for (Eigen::Index i = 0; i < v.size(); ++i) x.push_back(exact(static_cast<double>(v(i))));
  return x;
}

// Rounds tau to a binary fraction with `bits` fractional bits, towards the inside of the
// feasible interval being unknown: both neighbours are returned.
std::vector<Rational> short_neighbours(long double tau, int bits) {
  const long double scaled = std::ldexp(tau, bits);
  const Rational scale = Rational(BigInt(1) << bits);
  return {exact(static_cast<double>(std::floor(scaled))) / scale,
          exact(static_cast<double>(std::ceil(scaled))) / scale};
}

}  // namespace

std::vector<Rational> propose_multipliers(const Matrix& M, const Matrix& H) {
  const long double tau = detail::minimise_lambda_max(to_long_double(M), to_long_double(H));
  std::vector<Rational> out;
  auto add = [&out](const Rational& t) {
    if (t >= 0 && std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
  };
  for (int bits : {4, 12, 24, 40}) {
    for (const Rational& t : short_neighbours(tau, bits)) add(t);
  }
  add(exact(static_cast<double>(tau)));
  add(Rational(1));  // the natural multiplier of the PR sector (exact Riccati identity)
  return out;
}

std::vector<Vector> propose_cone_counterexamples(const Matrix& M, const Matrix& H,
                                                 std::size_t limit) {
  const detail::LMat Ml = to_long_double(M), Hl = to_long_double(H);
  const Eigen::Index n = Ml.rows();
  std::vector<detail::LVec> candidates = detail::directions(n);
  // At the dual optimum tau*, the top eigenvector of M - tau* H lies on the cone's boundary
  // where x^T M x is largest (S-lemma complementarity); add it and a few other taus.
  const long double tau_star = detail::minimise_lambda_max(Ml, Hl);
  for (long double tau : {tau_star, tau_star * (1 - 1e-6L), tau_star * (1 + 1e-6L), 0.0L, 0.5L,
                          1.0L, 2.0L, 10.0L, 1e3L}) {
    for (const auto& v : detail::eigenvectors(Ml - tau * Hl)) candidates.push_back(v);
  }
  // Thin cones: from each candidate v with v^T M v > 0, walk along x(c) = v + c u, u the most
  // negative eigenvector of H, to where the quadratic h(c) = x(c)^T H x(c) crosses zero, and
  // step just past each crossing into the cone (M's sign is kept by continuity if it is
  // positive on the boundary).
  const detail::LVec inward = detail::eigenvectors(-Hl).front();
  const long double huu = inward.dot(Hl * inward);
  const std::size_t raw = candidates.size();
  for (std::size_t k = 0; k < raw && huu < 0; ++k) {
    const detail::LVec v = candidates[k] / candidates[k].norm();
    const long double hvv = v.dot(Hl * v), hvu = v.dot(Hl * inward);
    if (hvv <= 0 || v.dot(Ml * v) <= 0) continue;  // already inside, or no use
    const long double disc = hvu * hvu - hvv * huu;
    if (disc < 0) continue;
    for (long double root : {(-hvu + std::sqrt(disc)) / huu, (-hvu - std::sqrt(disc)) / huu}) {
      for (long double past : {1e-12L, 1e-9L, 1e-6L, 1e-3L}) {
        candidates.push_back(v + (root + past * (std::fabs(root) + 1) *
                                             (root >= 0 ? 1 : -1)) * inward);
      }
    }
  }
  // Keep directions strictly inside the cone (so rounding to double keeps them inside) with a
  // positive value of the form, most positive first (relative to |x|^2 and the scale of M).
  const long double scale = 1 + Ml.cwiseAbs().maxCoeff() + Hl.cwiseAbs().maxCoeff();
  std::vector<std::pair<long double, detail::LVec>> kept;
  for (auto v : candidates) {
    v /= v.norm();
    const long double h = v.dot(Hl * v), m = v.dot(Ml * v);
    if (h < -1e-15L * scale && m > 1e-15L * scale) kept.emplace_back(m, v);
  }
  std::sort(kept.begin(), kept.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<Vector> out;
  for (std::size_t k = 0; k < kept.size() && out.size() < limit; ++k)
    out.push_back(to_rational(kept[k].second));
  return out;
}

long double smallest_shift(const Matrix& N, const Matrix& W) {
  return std::max(0.0L, -detail::smallest_generalized(to_long_double(N), to_long_double(W)));
}

}  // namespace imsmc::proofs::search
