// Shared helpers of the production tests: the reference-vector loader (exact decimal strings
// parsed to long double), the paper-default design quantities, and the rounding-error
// constants gamma_n = n u/(1 - n u) used by the tolerances derived from the cores' budgets.
#ifndef IMSMC_TESTS_PRODUCTION_TEST_UTIL_HPP
#define IMSMC_TESTS_PRODUCTION_TEST_UTIL_HPP

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "imsmc/production/gains.hpp"
#include "support/test_data.hpp"

namespace imsmc::production::test {

using LD = long double;

/// Unit roundoff of T and the classic gamma_n bound of n successive roundings.
template <typename T>
constexpr LD unit_roundoff() {
  return static_cast<LD>(std::numeric_limits<T>::epsilon()) / 2;
}
template <typename T>
constexpr LD gamma_n(int n) {
  return n * unit_roundoff<T>() / (1 - n * unit_roundoff<T>());
}

/// Decimal string -> long double (strtold rounds correctly to the 64-bit significand).
inline LD ld(const nlohmann::json& j) { return std::strtold(j.get<std::string>().c_str(), nullptr); }

/// Every record of tests/data/reference-vectors.jsonl whose request.op equals `op`
/// (independent 60-digit mpmath values; comment lines start with '#').
inline std::vector<nlohmann::json> reference_vectors(const std::string& op) {
  std::vector<nlohmann::json> out;
  for (const ::imsmc::test::DataLine& line : ::imsmc::test::reference_vector_lines()) {
    nlohmann::json j = nlohmann::json::parse(line.text);
    if (j["request"]["op"] == op) out.push_back(std::move(j));
  }
  if (out.empty()) throw std::runtime_error("no reference vector with op " + op);
  return out;
}

/// check(v) for each reference vector of `op`, of which there must be exactly `count`.
template <typename Check>
void for_each_reference_vector(const std::string& op, std::size_t count, Check check) {
  const auto vectors = reference_vectors(op);
  ASSERT_EQ(vectors.size(), count);
  for (const auto& v : vectors) check(v);
}

template <std::size_t N>
inline Matrix<LD, N> ld_matrix(const nlohmann::json& j) {
  Matrix<LD, N> m{};
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t k = 0; k < N; ++k) m[i][k] = ld(j[i][k]);
  return m;
}

/// Paper-1 discrete design ([P1 (47)]; T = 0.01, Q_d = 100 I, r = 0.91, K_d = 0.012),
/// values from the reference-vectors "design" record for pr_sector_discrete (45 digits).
struct DiscreteDesign {
  Matrix<LD, 2> Phi, P;
  Vector<LD, 2> Gamma, S;
  Matrix<LD, 2> Delta{{{91.0L, 0.0L}, {0.0L, 91.0L}}};
  LD SGamma;
  LD Kd = 0.012L;
};

inline DiscreteDesign paper1_discrete_design() {
  for (const auto& v : reference_vectors("design")) {
    if (v["request"]["spec"]["law"] != "pr_sector_discrete") continue;
    const auto& e = v["expected"];
    DiscreteDesign d{};
    d.Phi = ld_matrix<2>(e["Phi"]);
    d.P = ld_matrix<2>(e["P"]);
    d.Gamma = {ld(e["Gamma"][0][0]), ld(e["Gamma"][1][0])};
    d.S = {ld(e["S"][0]), ld(e["S"][1])};
    d.SGamma = ld(e["SGamma"]);
    return d;
  }
  std::abort();  // the shared data file is part of the project inputs
}

/// Running error analysis (first order plus the product's second-order term): a value of the
/// exact computation (long double) with an absolute bound on the error of the same operation
/// sequence evaluated in T. Used to turn a core's step-by-step budget into a tolerance.
template <typename T>
struct Ev {
  LD v;      ///< value of the exact operation sequence (evaluated in long double)
  LD e = 0;  ///< bound on |computed in T - exact|
  static constexpr LD u = unit_roundoff<T>();
  /// An input or coefficient stored in T: exact if `rounded` is false, else one rounding.
  static Ev in(LD x, bool rounded) { return Ev{x, rounded ? u * std::fabs(x) : 0}; }
  /// A gains coefficient: rounded to T once from a value within 2^-63 relative of exact.
  static Ev coef(LD x) { return Ev{x, (u + 4 * std::numeric_limits<LD>::epsilon()) * std::fabs(x)}; }
};
template <typename T>
Ev<T> operator+(Ev<T> a, Ev<T> b) {
  const LD v = a.v + b.v;
  return {v, a.e + b.e + Ev<T>::u * std::fabs(v)};
}
template <typename T>
Ev<T> operator-(Ev<T> a, Ev<T> b) {
  const LD v = a.v - b.v;
  return {v, a.e + b.e + Ev<T>::u * std::fabs(v)};
}
template <typename T>
Ev<T> operator-(Ev<T> a) {
  return {-a.v, a.e};
}
template <typename T>
Ev<T> operator*(Ev<T> a, Ev<T> b) {
  const LD v = a.v * b.v;
  return {v, std::fabs(a.v) * b.e + std::fabs(b.v) * a.e + a.e * b.e + Ev<T>::u * std::fabs(v)};
}
template <typename T>
Ev<T> reciprocal(Ev<T> a) {
  const LD v = 1 / a.v;
  return {v, a.e / (std::fabs(a.v) * (std::fabs(a.v) - a.e)) + Ev<T>::u * std::fabs(v)};
}
template <typename T>
Ev<T> sqrt(Ev<T> a) {
  const LD v = std::sqrt(a.v);
  const LD lo = std::sqrt(std::fmax(a.v - a.e, 0.0L));
  return {v, (v - lo) + Ev<T>::u * v};
}
/// glibc sin/cos: <= 1 ulp (2u relative) plus the argument's error (Lipschitz 1).
template <typename T>
Ev<T> cos(Ev<T> a) {
  const LD v = std::cos(a.v);
  return {v, a.e + 2 * Ev<T>::u * std::fabs(v)};
}
template <typename T>
Ev<T> sin(Ev<T> a) {
  const LD v = std::sin(a.v);
  return {v, a.e + 2 * Ev<T>::u * std::fabs(v)};
}

/// Paper-2 Table 1 machine ([P2 (1)]).
inline MotorParameters<LD> paper2_motor() {
  return MotorParameters<LD>{14.0L, 0.4L, 0.377L, 10.1L, 0.4128L, 2.0L, 0.01L};
}

}  // namespace imsmc::production::test

#endif  // IMSMC_TESTS_PRODUCTION_TEST_UTIL_HPP
