// Gains records of the production cores: exactly the coefficients each per-step core runs on,
// plus builders that derive them from the design quantities (docs/equations.md,
// [P1 (39)]-[P1 (47)] and [P2 (3)]-[P2 (16)-(19)]).
//
// Conventions. Every record is a plain aggregate of T (float or double) so that a generator
// (`imsmc design --emit-gains/--emit-header`) can fill it field by field with values rounded to
// nearest from the high-precision reference design. The builders `from_*` are the in-firmware
// alternative: they take the design quantities as arrays of any floating type D (float, double,
// long double), compute every derived coefficient in long double (64-bit significand) and
// round each one once to T, so a derived coefficient is within ~1 ulp of T of its exact value
// whenever the inputs are exact (the builders are not on the hot path; they use division, sqrt,
// exp freely). Units are SI: s, V, A, Wb, rad/s, N m, kg m^2, ohm, H.
//
// Working scalar. Each builder takes its working scalar L as a defaulted template parameter
// (long double), its maths found by argument-dependent lookup (`using std::exp; exp(x)`): a
// design tool runs the very same formulas at its own precision (T = L) to obtain the exact
// coefficients it rounds once. Field lists. Each record lists its coefficients once, in
// `visit_fields(g, f)` (f(name, member) each, in declaration order, as a serializer's archive
// visits members); `for_each_field(g, f)` calls it for any record, const or not.
#ifndef IMSMC_PRODUCTION_GAINS_HPP
#define IMSMC_PRODUCTION_GAINS_HPP

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "imsmc/production/math_internal.hpp"
#include "imsmc/production/status.hpp"

namespace imsmc::production {

/// A Gains record together with the verdict of the builder that produced it.
template <typename G>
struct BuildResult {
  G gains;        ///< always fully initialised (zeros where a value could not be formed)
  Status status;  ///< kOk, or the reason the record must not be used (then gains.validate() fails too)
};

/// Calls f(name, member) for each coefficient of the Gains record g (flags such as hysteresis
/// and mode are not coefficients).
template <typename G, typename Fn>
constexpr void for_each_field(G& g, Fn&& f) {
  std::remove_const_t<G>::visit_fields(g, f);
}

namespace internal {

/// Scalars a Gains record may hold: float and double for the cores, any non-integer number
/// type for a design tool reading the exact coefficients at its working precision.
template <typename T>
inline constexpr bool kIsGainsScalar = !std::is_integral_v<T> && !std::is_enum_v<T> && !std::is_pointer_v<T>;

template <typename T, std::size_t N>
constexpr bool symmetric_with_nonnegative_diagonal(const Matrix<T, N>& M) noexcept {
  for (std::size_t i = 0; i < N; ++i) {
    if (!(M[i][i] >= T(0))) return false;
    for (std::size_t j = i + 1; j < N; ++j) {
      if (!(M[i][j] == M[j][i])) return false;
    }
  }
  return true;
}

template <typename T, std::size_t N>
constexpr bool all_finite_matrix(const Matrix<T, N>& M) noexcept {
  bool ok = true;
  for (std::size_t i = 0; i < N; ++i) ok = ok && all_finite_array(M[i]);
  return ok;
}

template <typename T, typename D, std::size_t N>
constexpr Vector<T, N> round_vector(const Vector<D, N>& v) noexcept {
  Vector<T, N> r{};
  for (std::size_t i = 0; i < N; ++i) r[i] = static_cast<T>(v[i]);
  return r;
}

template <typename T, typename D, std::size_t N>
constexpr Matrix<T, N> round_matrix(const Matrix<D, N>& M) noexcept {
  Matrix<T, N> r{};
  for (std::size_t i = 0; i < N; ++i) r[i] = round_vector<T>(M[i]);
  return r;
}

/// T - (1 - e^{-alpha T})/alpha without cancellation: with h = alpha T this is
/// (h + expm1(-h))/alpha, and for |h| < 1/2 h + expm1(-h) is summed as its series
/// sum_{n>=2} (-h)^n/n! (direct subtraction would lose log10(2/h) digits).
template <typename L>
inline L t_minus_one_minus_a_over_alpha(const L& alpha, const L& T_s) noexcept {
  using std::expm1, std::fabs;
  const L h = alpha * T_s;
  if (fabs(h) < L(0.5)) {
    // |term ratio| <= h/3 < 1/6: 40 terms suffice in long double; a wider L goes on while a
    // term still changes the sum.
    L term = h * h / L(2);
    L sum = L(0);
    for (int n = 2; n < 100000; ++n) {
      const L next = sum + term;
      if (n >= 42 && next == sum) break;
      sum = next;
      term *= -h / static_cast<L>(n + 1);
    }
    return sum / alpha;
  }
  return (h + expm1(-h)) / alpha;
}

}  // namespace internal

// ---------------------------------------------------------------------------------------------
/// Discrete PR-sector law (paper 1 sec. 5, [P1 (47)]), state dimension N:
///   s_k = S_d x_k,  delta_k = sqrt(x_k^T Delta_d x_k),
///   u_k = 0 if |s_k| <= delta_k, else u_k = -(F x_k + kd_over_abs_sg * sign(s_k) * delta_k)
/// with F = (S_d Gamma)^{-1} S_d Phi and kd_over_abs_sg = K_d/|S_d Gamma|, which equals the
/// printed -(S_d Gamma)^{-1}(S_d Phi x + K_d sign(S_d Gamma s) delta).
/// With `hysteresis` the switch uses the inner sector |s| <= alpha delta ([P1 (38)] rule).
template <typename T, std::size_t N>
struct PrSectorDiscreteGains {
  static_assert(internal::kIsGainsScalar<T>, "a floating scalar (the cores take float or double)");
  static_assert(N >= 1, "state dimension N >= 1");
  Vector<T, N> S_d{};        ///< switching row S_d = Gamma^T P_d Phi / sqrt(1 + Gamma^T P_d Gamma)
  Vector<T, N> F{};          ///< (S_d Gamma)^{-1} S_d Phi (one row)
  T S_d_Gamma{};             ///< S_d Gamma (nonzero; its sign is folded into F)
  T kd_over_abs_sg{};        ///< K_d / |S_d Gamma| >= 0
  Matrix<T, N> Delta_d{};    ///< Delta_d = r Q_d, symmetric (exactly), PSD
  T alpha{};                 ///< inner-sector ratio in (0,1); read only when hysteresis
  bool hysteresis = false;   ///< optional inner-sector hysteresis (off = the printed law)
  template <typename Self, typename Fn>
  static constexpr void visit_fields(Self& g, Fn&& f) {  // the field list (for_each_field)
    f("S_d", g.S_d), f("F", g.F), f("S_d_Gamma", g.S_d_Gamma);
    f("kd_over_abs_sg", g.kd_over_abs_sg), f("Delta_d", g.Delta_d), f("alpha", g.alpha);
  }

  /// kOk, kInvalidGains (non-finite field, K_d/|S_d Gamma| < 0, Delta_d not exactly symmetric
  /// or a negative diagonal, alpha outside (0,1) with hysteresis), kSingularGain (S_d Gamma = 0).
  constexpr Status validate() const noexcept {
    if (!internal::all_finite_array(S_d) || !internal::all_finite_array(F) ||
        !internal::all_finite(S_d_Gamma, kd_over_abs_sg, alpha) ||
        !internal::all_finite_matrix(Delta_d)) {
      return Status::kInvalidGains;
    }
    if (S_d_Gamma == T(0)) return Status::kSingularGain;
    if (!(kd_over_abs_sg >= T(0))) return Status::kInvalidGains;
    if (!internal::symmetric_with_nonnegative_diagonal(Delta_d)) return Status::kInvalidGains;
    // One flat decision (alpha is finite here): MC/DC tools do not measure a negated nested one.
    if (hysteresis && (!(alpha > T(0)) || !(alpha < T(1)))) return Status::kInvalidGains;
    return Status::kOk;
  }

  /// From the design quantities Phi (N x N), Gamma (N), S_d (N), Delta_d (N x N, symmetric;
  /// only the upper triangle is read and mirrored), K_d >= 0 and, with hysteresis, alpha.
  /// kSingularGain if |S_d Gamma| <= 64 eps_T ||S_d||_1 ||Gamma||_inf (sign is rounding noise).
  template <typename D, typename L = long double>
  static BuildResult<PrSectorDiscreteGains> from_design(const Matrix<D, N>& Phi,
                                                        const Vector<D, N>& Gamma,
                                                        const Vector<D, N>& S_d_in,
                                                        const Matrix<D, N>& Delta, D Kd,
                                                        D alpha_in = D(0),
                                                        bool hysteresis_in = false) noexcept {
    using std::fabs, std::fmax;
    PrSectorDiscreteGains g{};
    L sg = L(0), s_norm = L(0), gamma_norm = L(0);
    for (std::size_t i = 0; i < N; ++i) {
      sg += static_cast<L>(S_d_in[i]) * static_cast<L>(Gamma[i]);
      s_norm += fabs(static_cast<L>(S_d_in[i]));
      gamma_norm = fmax(gamma_norm, fabs(static_cast<L>(Gamma[i])));
    }
    g.S_d = internal::round_vector<T>(S_d_in);
    g.S_d_Gamma = static_cast<T>(sg);
    for (std::size_t i = 0; i < N; ++i) {
      for (std::size_t j = i; j < N; ++j) {
        g.Delta_d[i][j] = static_cast<T>(Delta[i][j]);
        g.Delta_d[j][i] = g.Delta_d[i][j];
      }
    }
    g.alpha = static_cast<T>(alpha_in);
    g.hysteresis = hysteresis_in;
    const L eps = static_cast<L>(std::numeric_limits<T>::epsilon());
    if (!(fabs(sg) > L(64) * eps * s_norm * gamma_norm)) {
      return {g, Status::kSingularGain};
    }
    const L inv_sg = L(1) / sg;
    for (std::size_t j = 0; j < N; ++j) {
      L sphi = L(0);
      for (std::size_t i = 0; i < N; ++i) sphi += static_cast<L>(S_d_in[i]) * static_cast<L>(Phi[i][j]);
      g.F[j] = static_cast<T>(sphi * inv_sg);
    }
    g.kd_over_abs_sg = static_cast<T>(static_cast<L>(Kd) / fabs(sg));
    return {g, g.validate()};
  }

  /// As from_design, with S_d = Gamma^T P_d Phi / sqrt(1 + Gamma^T P_d Gamma) formed from the
  /// DARE solution P_d (N x N symmetric; [P1 (47)]).
  template <typename D, typename L = long double>
  static BuildResult<PrSectorDiscreteGains> from_riccati(const Matrix<D, N>& Phi,
                                                         const Vector<D, N>& Gamma,
                                                         const Matrix<D, N>& P_d,
                                                         const Matrix<D, N>& Delta, D Kd,
                                                         D alpha_in = D(0),
                                                         bool hysteresis_in = false) noexcept {
    using std::sqrt;
    Vector<L, N> pg{};  // P_d Gamma
    L gpg = L(0);
    for (std::size_t i = 0; i < N; ++i) {
      for (std::size_t j = 0; j < N; ++j) pg[i] += static_cast<L>(P_d[i][j]) * static_cast<L>(Gamma[j]);
      gpg += static_cast<L>(Gamma[i]) * pg[i];
    }
    const L inv_c = L(1) / sqrt(L(1) + gpg);
    Vector<L, N> S{};
    for (std::size_t j = 0; j < N; ++j) {
      for (std::size_t i = 0; i < N; ++i) S[j] += pg[i] * static_cast<L>(Phi[i][j]);
      S[j] *= inv_c;
    }
    Matrix<L, N> PhiL{}, DeltaL{};
    Vector<L, N> GammaL{};
    for (std::size_t i = 0; i < N; ++i) {
      GammaL[i] = static_cast<L>(Gamma[i]);
      for (std::size_t j = 0; j < N; ++j) {
        PhiL[i][j] = static_cast<L>(Phi[i][j]);
        DeltaL[i][j] = static_cast<L>(Delta[i][j]);
      }
    }
    return from_design<L, L>(PhiL, GammaL, S, DeltaL, static_cast<L>(Kd), static_cast<L>(alpha_in),
                          hysteresis_in);
  }
};

// ---------------------------------------------------------------------------------------------
/// Sampled continuous PR-sector law (paper 1 sec. 4, [P1 (39)], [P1 (38)]):
///   s = S x, delta = sqrt(x^T Delta x), u = -sigma (SB)^{-1}(S A x + K s) = -sigma G x
/// with the single precomputed row G = (S A + K S)/SB, and the hysteresis sigma of [P1 (38)].
template <typename T, std::size_t N>
struct PrSectorContinuousGains {
  static_assert(internal::kIsGainsScalar<T>, "a floating scalar (the cores take float or double)");
  static_assert(N >= 1, "state dimension N >= 1");
  Vector<T, N> S{};      ///< switching row S = B^T P (eq. 30-31)
  Vector<T, N> G{};      ///< (S A + K S) / SB (one row)
  T SB{};                ///< S B = B^T P B > 0
  Matrix<T, N> Delta{};  ///< Delta = r Q, symmetric (exactly), PSD
  T alpha{};             ///< inner sector |s| <= alpha delta, 0 < alpha < 1
  template <typename Self, typename Fn>
  static constexpr void visit_fields(Self& g, Fn&& f) {  // the field list (for_each_field)
    f("S", g.S), f("G", g.G), f("SB", g.SB), f("Delta", g.Delta), f("alpha", g.alpha);
  }

  /// kOk; kInvalidGains (non-finite, Delta not exactly symmetric / negative diagonal, alpha
  /// outside (0,1)); kSingularGain (SB <= 0: the law needs SB > 0, which P > 0 guarantees).
  constexpr Status validate() const noexcept {
    if (!internal::all_finite_array(S) || !internal::all_finite_array(G) ||
        !internal::all_finite(SB, alpha) || !internal::all_finite_matrix(Delta)) {
      return Status::kInvalidGains;
    }
    if (!(SB > T(0))) return Status::kSingularGain;
    if (!internal::symmetric_with_nonnegative_diagonal(Delta)) return Status::kInvalidGains;
    if (!(alpha > T(0) && alpha < T(1))) return Status::kInvalidGains;
    return Status::kOk;
  }

  /// From A (N x N), B (N), S (N), Delta (N x N, upper triangle read), K > 0, alpha.
  /// kSingularGain if SB <= 64 eps_T ||S||_1 ||B||_inf.
  template <typename D, typename L = long double>
  static BuildResult<PrSectorContinuousGains> from_design(const Matrix<D, N>& A,
                                                          const Vector<D, N>& B,
                                                          const Vector<D, N>& S_in,
                                                          const Matrix<D, N>& Delta_in, D K,
                                                          D alpha_in) noexcept {
    using std::fabs, std::fmax;
    PrSectorContinuousGains g{};
    L sb = L(0), s_norm = L(0), b_norm = L(0);
    for (std::size_t i = 0; i < N; ++i) {
      sb += static_cast<L>(S_in[i]) * static_cast<L>(B[i]);
      s_norm += fabs(static_cast<L>(S_in[i]));
      b_norm = fmax(b_norm, fabs(static_cast<L>(B[i])));
    }
    g.S = internal::round_vector<T>(S_in);
    g.SB = static_cast<T>(sb);
    for (std::size_t i = 0; i < N; ++i) {
      for (std::size_t j = i; j < N; ++j) {
        g.Delta[i][j] = static_cast<T>(Delta_in[i][j]);
        g.Delta[j][i] = g.Delta[i][j];
      }
    }
    g.alpha = static_cast<T>(alpha_in);
    const L eps = static_cast<L>(std::numeric_limits<T>::epsilon());
    if (!(sb > L(64) * eps * s_norm * b_norm)) return {g, Status::kSingularGain};
    const L inv_sb = L(1) / sb;
    for (std::size_t j = 0; j < N; ++j) {
      L sa = L(0);
      for (std::size_t i = 0; i < N; ++i) sa += static_cast<L>(S_in[i]) * static_cast<L>(A[i][j]);
      g.G[j] = static_cast<T>((sa + static_cast<L>(K) * static_cast<L>(S_in[j])) * inv_sb);
    }
    return {g, g.validate()};
  }

  /// As from_design with S = B^T P from the CARE solution P (eq. 30).
  template <typename D, typename L = long double>
  static BuildResult<PrSectorContinuousGains> from_riccati(const Matrix<D, N>& A,
                                                           const Vector<D, N>& B,
                                                           const Matrix<D, N>& P,
                                                           const Matrix<D, N>& Delta_in, D K,
                                                           D alpha_in) noexcept {
    Vector<L, N> S{}, BL{};
    Matrix<L, N> AL{}, DL{};
    for (std::size_t j = 0; j < N; ++j) {
      BL[j] = static_cast<L>(B[j]);
      for (std::size_t i = 0; i < N; ++i) {
        S[j] += static_cast<L>(B[i]) * static_cast<L>(P[i][j]);
        AL[j][i] = static_cast<L>(A[j][i]);
        DL[j][i] = static_cast<L>(Delta_in[j][i]);
      }
    }
    return from_design<L, L>(AL, BL, S, DL, static_cast<L>(K), static_cast<L>(alpha_in));
  }
};

// ---------------------------------------------------------------------------------------------
/// Induction-motor parameters for the paper-2 builders (Table 1): Rs, Rr [ohm]; Ls, Lr, M [H];
/// np pole pairs; J [kg m^2]. Preconditions: all > 0 and Ls Lr > M^2 (checked by builders).
template <typename D>
struct MotorParameters {
  D Rs, Ls, M, Rr, Lr, np, J;
};

namespace internal {

/// Paper-2 constants ([P2 (1)], [P2 (5)-(8)]) in the working scalar L, from the motor and T.
template <typename L>
struct Paper2Derived {
  L alpha, sigma, beta, gamma, mu, a, one_minus_a, c1, c2, c_theta;
  bool valid;
};

template <typename L, typename D>
inline Paper2Derived<L> paper2_derived(const MotorParameters<D>& m, D T_in) noexcept {
  using std::expm1;
  Paper2Derived<L> d{};
  const L Rs = m.Rs, Ls = m.Ls, M = m.M, Rr = m.Rr, Lr = m.Lr, np = m.np, J = m.J, T_s = T_in;
  d.valid = all_finite(Rs, Ls, M, Rr, Lr, np, J, T_s) && Rs > 0 && Ls > 0 && M > 0 && Rr > 0 &&
            Lr > 0 && np > 0 && J > 0 && T_s > 0 && Ls * Lr > M * M;
  if (!d.valid) return d;
  d.alpha = Rr / Lr;
  d.sigma = Ls - M * M / Lr;
  d.beta = M / (d.sigma * Lr);
  d.gamma = M * M * Rr / (d.sigma * Lr * Lr) + Rs / d.sigma;
  d.mu = L(1.5) * np * M / (J * Lr);
  d.one_minus_a = -expm1(-d.alpha * T_s);  // 1 - a without cancellation
  d.a = L(1) - d.one_minus_a;
  d.c1 = d.mu / d.alpha * d.one_minus_a;   // derived torque factor, no printed M ([P2 errata 1])
  d.c2 = L(2) * d.a * d.one_minus_a * M;
  d.c_theta = d.mu / d.alpha * t_minus_one_minus_a_over_alpha(d.alpha, T_s);
  return d;
}

}  // namespace internal

// ---------------------------------------------------------------------------------------------
/// Paper-2 discrete motor model step ([P2 (4)], derived torque factor):
///   tau = i_b psi_a - i_a psi_b
///   omega+ = omega + c1 tau - T_over_J TL
///   dtheta = T omega + c_theta tau - c_load_theta TL ;  theta+ = theta + dtheta
///   Psi+ = R(np dtheta)(a Psi + m_i i)
///   i+ = phi_ii i + phi_ipsi Psi - phi_wpsi omega J Psi + T_over_sigma u      (Euler current part)
template <typename T>
struct MotorDiscreteGains {
  static_assert(internal::kIsGainsScalar<T>, "a floating scalar (the cores take float or double)");
  T T_s{};           ///< sampling period T [s]
  T c1{};            ///< (mu/alpha)(1 - a)
  T T_over_J{};      ///< T/J
  T c_theta{};       ///< (mu/alpha)(T - (1 - a)/alpha)
  T c_load_theta{};  ///< T^2/(2J)
  T np{};            ///< pole pairs n_p
  T a{};             ///< e^{-alpha T}
  T m_i{};           ///< (1 - a) M
  T phi_ii{};        ///< 1 - T gamma
  T phi_ipsi{};      ///< T alpha beta
  T phi_wpsi{};      ///< T np beta
  T T_over_sigma{};  ///< T/sigma
  template <typename Self, typename Fn>
  static constexpr void visit_fields(Self& g, Fn&& f) {  // the field list (for_each_field)
    f("T_s", g.T_s), f("c1", g.c1), f("T_over_J", g.T_over_J), f("c_theta", g.c_theta);
    f("c_load_theta", g.c_load_theta), f("np", g.np), f("a", g.a), f("m_i", g.m_i);
    f("phi_ii", g.phi_ii), f("phi_ipsi", g.phi_ipsi), f("phi_wpsi", g.phi_wpsi), f("T_over_sigma", g.T_over_sigma);
  }

  /// kOk, or kInvalidGains if a field is not finite, T_s <= 0, np <= 0 or a not in (0,1).
  constexpr Status validate() const noexcept {
    if (!internal::all_finite(T_s, c1, T_over_J, c_theta, c_load_theta, np, a, m_i, phi_ii,
                              phi_ipsi, phi_wpsi, T_over_sigma)) {
      return Status::kInvalidGains;
    }
    if (!(T_s > T(0) && np > T(0) && a > T(0) && a < T(1))) return Status::kInvalidGains;
    return Status::kOk;
  }

  template <typename D, typename L = long double>
  static BuildResult<MotorDiscreteGains> from_motor(const MotorParameters<D>& m, D T_in) noexcept {
    const internal::Paper2Derived<L> d = internal::paper2_derived<L>(m, T_in);
    MotorDiscreteGains g{};
    if (!d.valid) return {g, Status::kInvalidGains};
    const L T_s = T_in;
    g.T_s = static_cast<T>(T_s);
    g.c1 = static_cast<T>(d.c1);
    g.T_over_J = static_cast<T>(T_s / static_cast<L>(m.J));
    g.c_theta = static_cast<T>(d.c_theta);
    g.c_load_theta = static_cast<T>(T_s * T_s / (L(2) * static_cast<L>(m.J)));
    g.np = static_cast<T>(m.np);
    g.a = static_cast<T>(d.a);
    g.m_i = static_cast<T>(d.one_minus_a * static_cast<L>(m.M));
    g.phi_ii = static_cast<T>(L(1) - T_s * d.gamma);
    g.phi_ipsi = static_cast<T>(T_s * d.alpha * d.beta);
    g.phi_wpsi = static_cast<T>(T_s * static_cast<L>(m.np) * d.beta);
    g.T_over_sigma = static_cast<T>(T_s / d.sigma);
    return {g, g.validate()};
  }
};

// ---------------------------------------------------------------------------------------------
/// Which flux/load values the block control runs on ([P2 step 1]).
enum class BlockControlMode : std::uint8_t {
  kFullState = 0,  ///< plant Psi_k, TL_k; flux prediction rotates by np * dtheta_k ([P2 (4)])
  kObserver = 1,   ///< observer estimates; flux prediction rotates by G_k = R(np T omega_k)
};

/// Default |Psi|^2 threshold [Wb^2] below which block control reports kFluxTooSmall. The
/// paper's smallest flux is |Psi(0)|^2 = 2e-6 Wb^2 ([P2 scenario]); at 1e-10 Wb^2 the desired current
/// x2d ~ |v|/(c |Psi|) is already ~1e5 |v|/c A, so nothing below it is a meaningful command.
inline constexpr double kDefaultPsi2Min = 1e-10;

/// Paper-2 block control ([P2 steps], the per-step algorithm) with the |i| observer.
template <typename T>
struct BlockControlGains {
  static_assert(internal::kIsGainsScalar<T>, "a floating scalar (the cores take float or double)");
  T T_s{};           ///< sampling period T [s]
  T a{};             ///< e^{-alpha T}
  T a2{};            ///< a^2
  T c1{};            ///< (mu/alpha)(1 - a)
  T inv_c1{};        ///< 1/c1
  T inv_c2{};        ///< 1/c2, c2 = 2 a (1 - a) M
  T T_over_J{};      ///< T/J
  T c_theta{};       ///< (mu/alpha)(T - (1 - a)/alpha)
  T c_load_theta{};  ///< T^2/(2J)
  T np{};            ///< pole pairs
  T npT{};           ///< np T (observer-mode rotation angle per rad/s)
  T m_i{};           ///< (1 - a) M
  T m2{};            ///< (1 - a)^2 M^2
  T phi_ii{};        ///< 1 - T gamma
  T phi_ipsi{};      ///< T alpha beta
  T phi_wpsi{};      ///< T np beta
  T sigma_over_T{};  ///< sigma/T = B_2^{-1} scale
  T k1{}, k2{};      ///< K_1 = diag(k1, k2), 0 < k_i < 1
  T u0{};            ///< voltage bound [V], > 0
  T u0_sq{};         ///< u0^2
  T g{};             ///< |i| observer gain, 0 < g < 2
  T psi2_min{};      ///< |Psi|^2 threshold [Wb^2], > 0 (see kFluxTooSmall)
  BlockControlMode mode = BlockControlMode::kFullState;
  template <typename Self, typename Fn>
  static constexpr void visit_fields(Self& g, Fn&& f) {  // the field list (for_each_field)
    f("T_s", g.T_s), f("a", g.a), f("a2", g.a2), f("c1", g.c1), f("inv_c1", g.inv_c1);
    f("inv_c2", g.inv_c2), f("T_over_J", g.T_over_J), f("c_theta", g.c_theta), f("c_load_theta", g.c_load_theta), f("np", g.np);
    f("npT", g.npT), f("m_i", g.m_i), f("m2", g.m2), f("phi_ii", g.phi_ii), f("phi_ipsi", g.phi_ipsi);
    f("phi_wpsi", g.phi_wpsi), f("sigma_over_T", g.sigma_over_T), f("k1", g.k1), f("k2", g.k2), f("u0", g.u0);
    f("u0_sq", g.u0_sq), f("g", g.g), f("psi2_min", g.psi2_min);
  }

  /// kOk, or kInvalidGains (non-finite field, T_s <= 0, a not in (0,1), k_i not in (0,1),
  /// u0 <= 0, g not in (0,2), psi2_min <= 0, sigma_over_T <= 0), kSingularGain (1/c1 or 1/c2
  /// zero, i.e. c overflowed, or not positive).
  constexpr Status validate() const noexcept {
    if (!internal::all_finite(T_s, a, a2, c1, inv_c1, inv_c2, T_over_J, c_theta, c_load_theta, np,
                              npT, m_i, m2, phi_ii, phi_ipsi, phi_wpsi, sigma_over_T) ||
        !internal::all_finite(k1, k2, u0, u0_sq, g, psi2_min)) {
      return Status::kInvalidGains;
    }
    if (!(inv_c1 > T(0) && inv_c2 > T(0))) return Status::kSingularGain;
    if (!(T_s > T(0) && a > T(0) && a < T(1) && k1 > T(0) && k1 < T(1) && k2 > T(0) &&
          k2 < T(1) && u0 > T(0) && u0_sq > T(0) && g > T(0) && g < T(2) && psi2_min > T(0) &&
          sigma_over_T > T(0))) {
      return Status::kInvalidGains;
    }
    return Status::kOk;
  }

  template <typename D, typename L = long double>
  static BuildResult<BlockControlGains> from_motor(const MotorParameters<D>& m, D T_in, D k1_in,
                                                   D k2_in, D u0_in, D g_in,
                                                   BlockControlMode mode_in,
                                                   D psi2_min_in = D(kDefaultPsi2Min)) noexcept {
    const internal::Paper2Derived<L> d = internal::paper2_derived<L>(m, T_in);
    BlockControlGains g{};
    g.k1 = static_cast<T>(k1_in);
    g.k2 = static_cast<T>(k2_in);
    g.u0 = static_cast<T>(u0_in);
    g.u0_sq = static_cast<T>(static_cast<L>(u0_in) * static_cast<L>(u0_in));
    g.g = static_cast<T>(g_in);
    g.psi2_min = static_cast<T>(psi2_min_in);
    g.mode = mode_in;
    if (!d.valid) return {g, Status::kInvalidGains};
    const L T_s = T_in, M = m.M, np = m.np, J = m.J;
    g.T_s = static_cast<T>(T_s);
    g.a = static_cast<T>(d.a);
    g.a2 = static_cast<T>(d.a * d.a);
    g.c1 = static_cast<T>(d.c1);
    g.inv_c1 = static_cast<T>(L(1) / d.c1);
    g.inv_c2 = static_cast<T>(L(1) / d.c2);
    g.T_over_J = static_cast<T>(T_s / J);
    g.c_theta = static_cast<T>(d.c_theta);
    g.c_load_theta = static_cast<T>(T_s * T_s / (L(2) * J));
    g.np = static_cast<T>(np);
    g.npT = static_cast<T>(np * T_s);
    g.m_i = static_cast<T>(d.one_minus_a * M);
    g.m2 = static_cast<T>(d.one_minus_a * d.one_minus_a * M * M);
    g.phi_ii = static_cast<T>(L(1) - T_s * d.gamma);
    g.phi_ipsi = static_cast<T>(T_s * d.alpha * d.beta);
    g.phi_wpsi = static_cast<T>(T_s * np * d.beta);
    g.sigma_over_T = static_cast<T>(d.sigma / T_s);
    return {g, g.validate()};
  }
};

// ---------------------------------------------------------------------------------------------
/// Paper-2 reduced-order flux/load observer ([P2 (15)], with c1):
///   w_hat+  = omega + c1 i^T J psi_hat - T_over_J TL_hat + l1 (omega - w_hat)
///   TL_hat+ = TL_hat + l2 (omega - w_hat)
///   psi_hat+ = G_k (a psi_hat + m_i i),  G_k = R(npT omega)
template <typename T>
struct FluxLoadObserverGains {
  static_assert(internal::kIsGainsScalar<T>, "a floating scalar (the cores take float or double)");
  T c1{};        ///< (mu/alpha)(1 - a)
  T T_over_J{};  ///< T/J
  T l1{}, l2{};  ///< observer gains (stable iff -1 < l1 < 3, -(1+l1)J/T < l2 < min(0, 2(1-l1))J/T)
  T a{};         ///< e^{-alpha T}
  T m_i{};       ///< (1 - a) M
  T npT{};       ///< np T
  template <typename Self, typename Fn>
  static constexpr void visit_fields(Self& g, Fn&& f) {  // the field list (for_each_field)
    f("c1", g.c1), f("T_over_J", g.T_over_J), f("l1", g.l1), f("l2", g.l2), f("a", g.a), f("m_i", g.m_i), f("npT", g.npT);
  }

  /// kOk, or kInvalidGains if a field is not finite or a not in (0,1). The (l1, l2) stability
  /// region is the design tool's concern (an unstable observer is still well defined).
  constexpr Status validate() const noexcept {
    if (!internal::all_finite(c1, T_over_J, l1, l2, a, m_i, npT)) return Status::kInvalidGains;
    if (!(a > T(0) && a < T(1))) return Status::kInvalidGains;
    return Status::kOk;
  }

  template <typename D, typename L = long double>
  static BuildResult<FluxLoadObserverGains> from_motor(const MotorParameters<D>& m, D T_in, D l1_in,
                                                       D l2_in) noexcept {
    const internal::Paper2Derived<L> d = internal::paper2_derived<L>(m, T_in);
    FluxLoadObserverGains g{};
    g.l1 = static_cast<T>(l1_in);
    g.l2 = static_cast<T>(l2_in);
    if (!d.valid) return {g, Status::kInvalidGains};
    const L T_s = T_in;
    g.c1 = static_cast<T>(d.c1);
    g.T_over_J = static_cast<T>(T_s / static_cast<L>(m.J));
    g.a = static_cast<T>(d.a);
    g.m_i = static_cast<T>(d.one_minus_a * static_cast<L>(m.M));
    g.npT = static_cast<T>(static_cast<L>(m.np) * T_s);
    return {g, g.validate()};
  }
};

}  // namespace imsmc::production

#endif  // IMSMC_PRODUCTION_GAINS_HPP
