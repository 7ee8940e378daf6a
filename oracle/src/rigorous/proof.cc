// Proved verdicts against an enclosure (declared in imsmc/oracle/rigorous/proof.hpp). All
// comparisons are between exact rationals: nothing here rounds.
#include "imsmc/oracle/rigorous/proof.hpp"

#include <algorithm>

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
