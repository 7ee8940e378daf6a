// Proved verdicts (docs/rigorous.md, "Proved verdicts"): one sample of a production or external
// controller judged against the rigorous enclosure of the deployed law instead of a
// high-precision estimate. Each output is within its error budget of EVERY point of the
// enclosure (proved_match), of NO point of it (proved_mismatch), or neither (undecided).
#ifndef IMSMC_ORACLE_RIGOROUS_PROOF_HPP
#define IMSMC_ORACLE_RIGOROUS_PROOF_HPP

#include <cstdint>
#include <utility>

#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/rigorous/enclosure.hpp"
#include "imsmc/reference/numeric_io.hpp"

namespace imsmc::oracle::rigorous {

enum class Proof { kProvedMatch, kUndecided, kProvedMismatch };

/// "proved_match", "undecided", "proved_mismatch".
const char* proof_name(Proof p);

/// The verdict of a sample from the verdicts of its parts: any proved mismatch makes it a proved
/// mismatch; else any undecided part makes it undecided; else it is a proved match.
Proof combine(Proof a, Proof b);

/// The exact rational value of a binary number (a double, or the oracle's Float128 tolerances
/// and sensitivities): what a proof compares, never a rounding of it.
template <typename T>
reference::Rational exact(const T& value) {
  return reference::to_rational(value);
}

/// An output `produced` (an exact binary number) against the enclosure of the exact value, with
/// an absolute error budget `budget` >= 0 (an exact rational; the budget is the claim judged):
///   proved_match    when [lo, hi] lies inside [produced - budget, produced + budget];
///   proved_mismatch when [lo, hi] and [produced - budget, produced + budget] are disjoint;
///   undecided       otherwise (the enclosure straddles the budget's edge).
Proof prove_output(const Interval& exact, const reference::Rational& produced, const reference::Rational& budget);

/// A decision the controller took (`produced`) against the law's three-valued decision.
/// `beyond_sensitivity`: the enclosure of the decision's margin lies wholly outside the
/// controller's rounding sensitivity of that margin, so rounding cannot have flipped it.
///   equal to a certain decision                        -> proved_match;
///   different from a certain decision, beyond_sensitivity -> proved_mismatch;
///   different, within the sensitivity, or the law undecided -> undecided (either branch may be
///   taken by a correct controller: the plain check's `boundary`).
Proof prove_decision(Decision exact, bool produced, bool beyond_sensitivity);

/// The largest |produced - v| over v in [lo, hi]: the production error the budget campaign
/// measures against the enclosure (an upper bound of the true error, exact).
reference::Rational worst_error(const Interval& exact, const reference::Rational& produced);

/// The sign of a - b (-1, 0, 1), exactly, by cross-multiplying the normalised fractions: Boost
/// 1.74's rational comparison expands continued fractions, many times slower on the wide dyadic
/// endpoints of an enclosure (what a campaign of 10^6 proofs per core compares).
int compare_exact(const reference::Rational& a, const reference::Rational& b);

/// [min, max] of |v| over an enclosure (exact).
std::pair<reference::Rational, reference::Rational> abs_range(const Interval& v);

/// The sector margin |s| - c delta (c >= 0; [P1 (39)]'s sector c = 1, its inner region c = alpha)
/// lies wholly outside [-sensitivity, sensitivity] for every s and delta of their enclosures:
/// rounding within that sensitivity cannot have flipped the decision (prove_decision's `beyond`).
bool sector_margin_beyond(const Interval& s, const Interval& delta, const reference::Rational& c,
                          const reference::Rational& sensitivity);

/// The saturation margin ||u_eq|| - sqrt(u0_sq) ([P2 (12)]: the law saturates when ||u_eq||^2 >
/// u0_sq, the deployed u0_sq) lies wholly outside [-sensitivity, sensitivity] for every u_eq of
/// the enclosures `ua`, `ub`. Read on squares with U >= sqrt(u0_sq) a rational: ||u_eq||^2 >
/// u0_sq + 2 sens U + sens^2, or ||u_eq||^2 < u0_sq - 2 sens U + sens^2 with sqrt(u0_sq) > sens.
bool saturation_margin_beyond(const Interval& ua, const Interval& ub, double u0_sq,
                              const reference::Rational& sensitivity);

/// The flux guard's margins ([P2 step 10]) at a block-control input, exact: m0 = |Psi|^2 -
/// psi2_min and m1 = |a Psi + m_i i|^2 - psi2_min, with their rounding sensitivities in the
/// coefficients' scalar, s0 = 4 gamma_2 |Psi|^2 and s1 = 4 gamma_6 (Qa^2 + Qb^2), Q the sums of the
/// absolute terms of a Psi + m_i i (gamma_n of compare.hpp; the factor 4 as in the plain check's
/// saturation sensitivity).
struct FluxGuardMargins {
  reference::Rational m0, m1, s0, s1;
  /// Both margins beyond their sensitivities: rounding cannot have flipped the guard.
  bool beyond() const;
  /// {"psi_sq_minus_min", "psi_next_sq_minus_min", "sensitivities", "rounded"}, rounded to double.
  Json to_json() const;
};
/// The flux guard's margins of the deployed coefficients `g` (a, m_i, psi2_min, g.scalar) at
/// Psi = (psi_alpha, psi_beta), i = (i_alpha, i_beta) taken exactly.
FluxGuardMargins flux_guard_margins(const DeployedCoefficients& g, double psi_alpha, double psi_beta, double i_alpha,
                                    double i_beta);

/// Counts of proved verdicts (summed over rows, cases, shards).
struct ProofTally {
  std::uint64_t proved_match = 0, undecided = 0, proved_mismatch = 0;
  void add(Proof p);
  void add(const ProofTally& other);
  /// {"proved_match": n, "undecided": n, "proved_mismatch": n}.
  Json to_json() const;
};

}  // namespace imsmc::oracle::rigorous

#endif  // IMSMC_ORACLE_RIGOROUS_PROOF_HPP
