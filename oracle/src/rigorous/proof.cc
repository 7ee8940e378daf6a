// Proved verdicts against an enclosure (declared in imsmc/oracle/rigorous/proof.hpp). All
// comparisons are between exact rationals: nothing here rounds.
#include "imsmc/oracle/rigorous/proof.hpp"

#include <algorithm>
#include <cmath>

#include "imsmc/oracle/compare/compare.hpp"

namespace imsmc::oracle::rigorous {

using reference::Rational;

const char* proof_name(Proof p) {
  constexpr const char* kNames[] = {"proved_match", "undecided", "proved_mismatch"};  // in enum order
  return kNames[static_cast<int>(p)];
}

Proof combine(Proof a, Proof b) { return std::max(a, b); }  // the enum is ordered by severity

int compare_exact(const Rational& a, const Rational& b) {
  const reference::BigInt left = numerator(a) * denominator(b), right = numerator(b) * denominator(a);
  return left < right ? -1 : (right < left ? 1 : 0);
}

Proof prove_output(const Interval& exact, const Rational& produced, const Rational& budget) {
  const Rational low = produced - budget, high = produced + budget;
  if (compare_exact(low, exact.lo) <= 0 && compare_exact(exact.hi, high) <= 0) return Proof::kProvedMatch;
  if (compare_exact(exact.hi, low) < 0 || compare_exact(high, exact.lo) < 0) return Proof::kProvedMismatch;
  return Proof::kUndecided;
}

Proof prove_decision(Decision exact, bool produced, bool beyond_sensitivity) {
  if (exact == Decision::kUndecided) return Proof::kUndecided;
  if ((exact == Decision::kTrue) == produced) return Proof::kProvedMatch;
  return beyond_sensitivity ? Proof::kProvedMismatch : Proof::kUndecided;
}

Rational worst_error(const Interval& exact, const Rational& produced) {
  const Rational below = abs(produced - exact.lo), above = abs(exact.hi - produced);
  return compare_exact(below, above) < 0 ? above : below;
}

std::pair<Rational, Rational> abs_range(const Interval& v) {
  if (v.lo >= 0) return {v.lo, v.hi};
  if (v.hi <= 0) return {-v.hi, -v.lo};
  return {Rational(0), std::max(Rational(-v.lo), v.hi)};
}

bool sector_margin_beyond(const Interval& s, const Interval& delta, const Rational& c, const Rational& sensitivity) {
  const auto [s_lo, s_hi] = abs_range(s);
  return s_lo - c * delta.hi > sensitivity || s_hi - c * delta.lo < -sensitivity;
}

bool saturation_margin_beyond(const Interval& ua, const Interval& ub, double u0_sq, const Rational& sens) {
  const auto [a_lo, a_hi] = abs_range(ua);
  const auto [b_lo, b_hi] = abs_range(ub);
  const Rational n2_lo = a_lo * a_lo + b_lo * b_lo, n2_hi = a_hi * a_hi + b_hi * b_hi, q = exact(u0_sq);
  double root = std::sqrt(u0_sq);
  while (exact(root) * exact(root) < q) root = std::nextafter(root, INFINITY);
  double below = root;
  while (exact(below) * exact(below) > q) below = std::nextafter(below, 0.0);
  const Rational U = exact(root);
  if (n2_lo > q + 2 * sens * U + sens * sens) return true;
  return exact(below) > sens && n2_hi < q - 2 * sens * U + sens * sens;
}

bool FluxGuardMargins::beyond() const { return abs(m0) > s0 && abs(m1) > s1; }

Json FluxGuardMargins::to_json() const {
  auto d = [](const Rational& q) { return reference::to_decimal(reference::from_rational<double>(q), 6); };
  return Json{{"psi_sq_minus_min", d(m0)}, {"psi_next_sq_minus_min", d(m1)}, {"sensitivities", {d(s0), d(s1)}},
              {"rounded", "to double for display"}};
}

FluxGuardMargins flux_guard_margins(const DeployedCoefficients& g, double psi_alpha, double psi_beta, double i_alpha,
                                    double i_beta) {
  const bool single = g.scalar == GainsScalar::kFloat;
  const Rational gamma2 = exact(single ? gamma_n<float>(2) : gamma_n<double>(2));
  const Rational gamma6 = exact(single ? gamma_n<float>(6) : gamma_n<double>(6));
  const Rational pa = exact(psi_alpha), pb = exact(psi_beta), ia = exact(i_alpha), ib = exact(i_beta);
  const Rational a = exact(g.at("a")), m = exact(g.at("m_i")), min = exact(g.at("psi2_min"));
  const Rational qa = a * pa + m * ia, qb = a * pb + m * ib;
  const Rational Qa = abs(a * pa) + abs(m * ia), Qb = abs(a * pb) + abs(m * ib);
  FluxGuardMargins f;
  f.m0 = pa * pa + pb * pb - min;
  f.m1 = qa * qa + qb * qb - min;
  f.s0 = 4 * gamma2 * (pa * pa + pb * pb);
  f.s1 = 4 * gamma6 * (Qa * Qa + Qb * Qb);
  return f;
}

void ProofTally::add(Proof p) {
  if (p == Proof::kProvedMatch) ++proved_match;
  if (p == Proof::kUndecided) ++undecided;
  if (p == Proof::kProvedMismatch) ++proved_mismatch;
}

void ProofTally::add(const ProofTally& other) {
  proved_match += other.proved_match;
  undecided += other.undecided;
  proved_mismatch += other.proved_mismatch;
}

Json ProofTally::to_json() const {
  return Json{{"proved_match", proved_match}, {"undecided", undecided}, {"proved_mismatch", proved_mismatch}};
}

}  // namespace imsmc::oracle::rigorous
