// Small exact helpers the proof tests share: powers of two as rationals, and an obligation of a
// result list by its id.
#ifndef IMSMC_TESTS_PROOFS_PROOF_TEST_HELPERS_HPP
#define IMSMC_TESTS_PROOFS_PROOF_TEST_HELPERS_HPP

#include <stdexcept>
#include <string>
#include <vector>

#include "imsmc/proofs/obligations.hpp"
#include "imsmc/proofs/rational.hpp"

namespace imsmc::test {

/// 2^e exactly.
inline proofs::Rational pow2(int e) {
  using proofs::BigInt;
  using proofs::Rational;
  return e >= 0 ? Rational(BigInt(1) << e) : Rational(1) / Rational(BigInt(1) << -e);
}

/// The obligation `id` of `results`. @throws std::runtime_error when it is absent.
inline const proofs::ObligationResult& find(const std::vector<proofs::ObligationResult>& results,
                                            const std::string& id) {
  for (const auto& r : results)
    if (r.id == id) return r;
  throw std::runtime_error("no obligation " + id);
}

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_PROOFS_PROOF_TEST_HELPERS_HPP
