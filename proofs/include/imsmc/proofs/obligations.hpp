// Proof obligations for a deployed design: each checks one hypothesis of the papers' stability
// results on the exact rational values of the coefficients the firmware runs, and reports it as
// proved, refuted (with a witness) or unknown.
//
// The API takes exact rationals (build them with proofs::exact from the deployed float/double
// Gains, or with exact_text from the spec's decimal strings), so the glue from production Gains
// and `imsmc prove` is a thin layer. Claims, derivations and what is trusted: proofs/docs/*.md.
// Witness values are exact "p/q" strings (proofs::to_string); fields ending in `_approx` are
// decimal renderings for readers and are never part of a proof.
#ifndef IMSMC_PROOFS_OBLIGATIONS_HPP
#define IMSMC_PROOFS_OBLIGATIONS_HPP

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "imsmc/proofs/rational.hpp"

namespace imsmc::proofs {

enum class Status { kProved, kRefuted, kUnknown };

/// "proved", "refuted", "unknown".
std::string to_string(Status status);

struct ObligationResult {
  std::string id;        ///< stable identifier, e.g. "observer.jury_19"
  std::string claim;     ///< the claim in readable mathematics
  std::string equation;  ///< where it comes from: paper equation and docs/equations.md tag
  Status status = Status::kUnknown;
  nlohmann::json witness = nlohmann::json::object();  ///< exact values behind the verdict
};

/// {"id", "claim", "equation", "status", "witness"} as in the certificate format (proofs/README.md).
nlohmann::json to_json(const ObligationResult& result);
bool all_proved(const std::vector<ObligationResult>& results);

/// Exact JSON renderings used in witnesses: "p/q" strings, arrays, arrays of rows.
nlohmann::json json_exact(const Rational& value);
nlohmann::json json_exact(const Vector& value);
nlohmann::json json_exact(const Matrix& value);

// ---------------------------------------------------------------------------------------------
// Paper 2: block control and observers ([P2 (9)], [P2 (12)], [P2 Im observer], [P2 (16)-(19)]).

/// Rigorous enclosure lower <= exp(-x) <= upper of exp(-x) for x >= 0, from the Taylor
/// polynomial E_N(x) = sum_{k<=N} x^k/k!: exp(x) >= E_N(x), and exp(x) <= E_N(x)/(1 - t) with
/// t = x^(N+1)/(N+1)! < 1 (Lagrange remainder, e^xi <= e^x). N grows until t < 2^-120 (or
/// N = 200). @throws InputError("out_of_range", "x", ...) for x < 0.
struct Enclosure {
  Rational lower, upper;
};
Enclosure exp_neg_enclosure(const Rational& x);

/// Deployed block-control and observer coefficients (paper 2), as exact rationals.
struct BlockControlCertificateInput {
  Rational k1, k2;   ///< K_1 = diag(k1, k2), eq. (9)
  Rational u0;       ///< control bound [V], eq. (12)
  Rational g;        ///< current-magnitude observer gain
  Rational l1, l2;   ///< flux/load observer gains, eq. (15)
  Rational T_over_J; ///< coefficient T/J [s/(kg m^2)] as the observer uses it, eq. (15)
  Rational alpha_T;  ///< alpha T = (Rr/Lr) T, exact from the spec (dimensionless)
  std::optional<Rational> a;  ///< the deployed a ~ exp(-alpha T), when the firmware stores it
  /// The spec's Rr [Ohm], Lr [H] and T [s] alpha_T was formed from, carried by certificates so
  /// that the re-check recomputes alpha_T = (Rr/Lr) T instead of trusting it.
  std::optional<Rational> Rr, Lr, T;
  /// The deployed sigma/T = B_2^{-1} scale of u_eq = (sigma/T) f2bar ([P2 (12)]), when known:
  /// block_control.saturated_reaching is decided on the model B_2 = (T/sigma) I it defines.
  std::optional<Rational> sigma_over_T;
};

/// Largest alpha T the flux-contraction enclosure accepts (a sampled motor model has
/// alpha T = (Rr/Lr) T far below 1; the bound keeps the Taylor enclosure cheap).
inline constexpr int kMaxAlphaT = 16;

/// Obligations (ids): block_control.k1_range, block_control.k2_range, block_control.u0_positive,
/// block_control.saturated_reaching (reaching under saturation, paper 2 eq. (13), [P2 (12)]: for every S_k, d_k
/// with ||u_eq|| > u0 and ||d_k|| < (T/sigma) u0, ||S_{k+1}|| < ||S_k||; see
/// proofs/docs/block_control.md), observer.g_range, observer.flux_contraction (a = exp(-alpha T) < 1, rigorous enclosure; plus
/// 0 <= a_deployed < 1 when `a` is given), observer.jury_19.
/// @throws InputError("out_of_range", "alpha_T", ...) for alpha_T > kMaxAlphaT.
std::vector<ObligationResult> prove_block_control(const BlockControlCertificateInput& in);

/// Jury conditions of (19) for P(z) = z^2 + (l1 - 1) z - l1 - (T/J) l2 alone.
ObligationResult prove_observer_jury(const Rational& l1, const Rational& l2,
                                     const Rational& T_over_J);

// ---------------------------------------------------------------------------------------------
// Paper 1: PR-sliding sectors ([P1 (30)], [P1 (40)], [P1 (47)]). Generic matrix obligations.

/// P > 0 (id `<prefix>.P_positive_definite`). Witness when refuted: x with x^T P x <= 0.
ObligationResult prove_positive_definite(const std::string& id, const std::string& name,
                                         const std::string& equation, const Matrix& M);
/// Delta >= 0 and Delta != 0. Witness when refuted: x with x^T Delta x < 0, or "Delta = 0".
ObligationResult prove_sector_matrix(const std::string& id, const std::string& equation,
                                     const Matrix& Delta);
/// R >= 0. Witness when refuted: x with x^T R x < 0.
ObligationResult prove_positive_semidefinite(const std::string& id, const std::string& name,
                                             const std::string& equation, const Matrix& M);

/// The sector claim: for every x with (S x)^2 <= x^T Delta x:  x^T D x <= -(1 - eps) x^T R x,
/// where D is the Lyapunov form of the unforced system (A^T P + P A, or Phi^T P Phi - P plus a
/// rounding cover). Certificate: tau >= 0 (proposed by search::propose_multipliers) with
/// D + (1 - eps) R - tau (S^T S - Delta) <= 0, checked exactly. Refutation: a state x in the
/// cone with x^T (D + (1 - eps) R) x > 0 (proposed by search, checked exactly). Otherwise
/// unknown.
ObligationResult prove_sector_decrease(const std::string& id, const std::string& claim,
                                       const std::string& equation, const Matrix& D,
                                       const Matrix& S, const Matrix& Delta, const Matrix& R,
                                       const Rational& eps);

/// Deployed continuous PR-sector design (paper 1, sec. 4).
struct ContinuousSectorCertificateInput {
  Matrix A, B;     ///< plant (6): n x n, n x 1 (exact spec values)
  Matrix Q;        ///< Riccati weight (30), n x n (exact spec value)
  Rational r;      ///< Delta = r Q, R = (1 - r) Q design choice, 0 < r < 1
  Rational alpha;  ///< inner-sector ratio (37), 0 < alpha < 1
  Rational K;      ///< gain of (39) as deployed
  Matrix P;        ///< Lyapunov matrix (deployed / rounded solution of (30))
  Matrix S;        ///< switching row (34) as deployed, 1 x n
  Matrix Delta;    ///< sector matrix (35)-(36) as deployed
  Matrix R;        ///< decrease weight as deployed
  /// The SB the firmware stores (a rounding of S B), carried for readers. No obligation uses
  /// it: the gain hypothesis needs the plant's S B, formed exactly from S and B.
  std::optional<Rational> SB;
  /// The deployed feedback row G of u = -sigma G x (1 x n), when the firmware stores it
  /// (production folds K into G = (S A + K S)/SB); else formed exactly from S, A, K, S B.
  std::optional<Matrix> G;
  Rational eps;    ///< margin of the sector claim, 0 <= eps < 1 (the Riccati identity no
                   ///< longer holds exactly after rounding)
};

/// K > max(SB/2, K0) with K0 > 0 satisfying (40): 2 K0 alpha^2 r Q + S^T S A + A^T S^T S > 0.
/// Proved with a rational K0 < K (proposed from the generalized eigenvalue, checked by exact
/// LDL^T). Refuted when K <= SB/2 (the violated inequality), or when 2 K alpha^2 r Q + N is
/// not positive definite (a witness x; then no K0 <= K can satisfy (40) since Q >= 0). A
/// refutation also reports, when found, a counterexample direction: a state x outside the
/// inner sector ((S x)^2 > alpha^2 x^T Delta x) where the closed-loop derivative of
/// L = x^T P x under (39) with sigma = 1 is positive.
ObligationResult prove_gain_hypothesis(const ContinuousSectorCertificateInput& in);

/// The decrease the deployed law actually delivers where it is active: for every x outside the
/// inner sector, (S x)^2 >= alpha^2 x^T Delta x, the derivative of L = x^T P x under
/// u = -G x (sigma = 1) satisfies x^T (A^T P + P A - P B G - G^T B^T P) x <= -eps x^T R x.
/// This is what the gain hypothesis is sufficient for ([P1 (40)]); it is checked on the
/// deployed G directly, by the same S-lemma certificate / counterexample scheme.
ObligationResult prove_active_decrease(const ContinuousSectorCertificateInput& in);

/// Obligations (ids): pr_continuous.P_positive_definite, pr_continuous.Delta_psd_nonzero,
/// pr_continuous.R_psd, pr_continuous.gain_hypothesis, pr_continuous.sector_decrease,
/// pr_continuous.active_decrease.
/// @throws InputError naming the field for inconsistent dimensions or eps outside [0, 1).
std::vector<ObligationResult> prove_continuous_sector(const ContinuousSectorCertificateInput& in);

/// Deployed discrete PR-sector design (paper 1, sec. 5).
struct DiscreteSectorCertificateInput {
  Matrix Phi, Gamma;  ///< deployed ZOH model (41): n x n, n x 1
  /// Rigorous bound rho >= ||Phi_exact - Phi||_2 from the reference (the deployed Phi is a
  /// rounding of e^{A Ts}); the sector claim is proved for every Phi' within rho of Phi.
  Rational Phi_gap_bound;
  Matrix P;      ///< P_d (deployed DARE solution (47))
  Matrix S;      ///< S_d as deployed, 1 x n
  Matrix Delta;  ///< Delta_d as deployed
  Matrix R;      ///< R_d = (1 - r) Q
  Rational eps;  ///< margin, 0 <= eps < 1
  /// The deployed discrete law ([P1 (47)], production PrSectorDiscreteGains) outside the sector:
  /// u = -(F x + kd_over_abs_sg sign(s) delta), F = (S_d Gamma)^{-1} S_d Phi (1 x n),
  /// kd_over_abs_sg = K_d/|S_d Gamma| >= 0. Without them pr_discrete.active_decrease is refuted
  /// ("the law's coefficients are not given").
  std::optional<Matrix> F;
  std::optional<Rational> kd_over_abs_sg;
  /// The exact spec values Phi, rho and R_d derive from (paper 1 eq. (41), sec. 5.1), carried
  /// by certificates so that the re-check re-derives rho from exp(A Ts) and R_d = (1 - r) Q.
  struct Plant {
    Matrix A, B;  ///< n x n, n x 1
    Rational Ts;  ///< sampling period [s]
    Matrix Q;     ///< n x n
    Rational r;   ///< 0 < r < 1
  };
  std::optional<Plant> plant;
};

/// Shapes and ranges of the inputs (what the prove_* functions check first).
/// @throws InputError naming the field ("P", "eps", ...).
void validate(const ContinuousSectorCertificateInput& in);
void validate(const DiscreteSectorCertificateInput& in);

/// Obligations (ids): pr_discrete.P_positive_definite, pr_discrete.Delta_psd_nonzero,
/// pr_discrete.R_psd, pr_discrete.S_Gamma_nonzero, pr_discrete.sector_decrease,
/// pr_discrete.active_decrease (see prove_discrete_active_decrease). The sector claim
/// for u = 0: for every x with (S_d x)^2 <= x^T Delta_d x and every Phi' with
/// ||Phi' - Phi||_2 <= rho:  x^T (Phi'^T P Phi' - P) x <= -(1 - eps) x^T R_d x, from
/// x^T (Phi'^T P Phi' - Phi^T P Phi) x <= (2 rho ||P Phi||_2 + rho^2 ||P||_2) |x|^2 with the
/// spectral norms bounded by Frobenius norms (exact rational upper bounds of the square roots).
std::vector<ObligationResult> prove_discrete_sector(const DiscreteSectorCertificateInput& in);

/// The decrease the deployed discrete law delivers where it acts: for every x with
/// (S_d x)^2 >= x^T Delta_d x and u = -(F x + kd_over_abs_sg sign(s) delta), and every plant
/// (Phi', Gamma') within rho_zoh of the model (Phi, Gamma) (rho_zoh >= ||[e^{A Ts} - Phi,
/// Gamma_exact - Gamma]||_2, re-derived from the plant when given, else 0):
/// L(x_{k+1}) - L(x_k) <= -eps x^T R_d x. Decided through the sufficient quadratic condition
/// of Young's inequality 2 kappa |delta m^T x| <= kappa (theta (m^T x)^2 + delta^2/theta) for a
/// rational theta > 0 (proposed by search, carried in the witness) and an S-lemma certificate;
/// refuted by an exact state of the deployed model (the sign of a + b sqrt(c) decided exactly).
ObligationResult prove_discrete_active_decrease(const DiscreteSectorCertificateInput& in);

// ---------------------------------------------------------------------------------------------
// Re-checking a certificate

/// The complete obligation set of a law ("block_control", "pr_sector_continuous",
/// "pr_sector_discrete"), in the order prove_* emits it; empty for any other name.
std::vector<std::string> obligation_ids(const std::string& law);

/// Re-checks one emitted obligation (its JSON {"id", "status", "witness", ...}) against the
/// exact inputs with the kernel alone: a "proved" cone claim's tau, or the gain hypothesis's K0,
/// must pass the exact check; a "refuted" one's state x (or violated inequality) must refute;
/// obligations decided without any search (ranges, Jury, enclosure, definiteness, S_d Gamma) are
/// re-decided and must agree in status and witness. Returns false for "unknown", an unknown id,
/// malformed JSON, or anything that does not re-check.
bool recheck(const BlockControlCertificateInput& in, const nlohmann::json& obligation);
bool recheck(const ContinuousSectorCertificateInput& in, const nlohmann::json& obligation);
bool recheck(const DiscreteSectorCertificateInput& in, const nlohmann::json& obligation);

}  // namespace imsmc::proofs

#endif  // IMSMC_PROOFS_OBLIGATIONS_HPP
