// Shared pieces of the prove room (not installed): the stability proof of a set of deployed
// records, used by the spec's own certificate (prove_certificate.cc) and by the certificate of
// a user's gains file (prove_gains.cc).
#ifndef IMSMC_ORACLE_SRC_PROVE_PROVE_PARTS_HPP
#define IMSMC_ORACLE_SRC_PROVE_PROVE_PARTS_HPP

#include <string>
#include <vector>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/proofs/obligations.hpp"
#include "imsmc/proofs/rational.hpp"

namespace imsmc::oracle::detail {

/// Longest literal a spec entry may hold for `imsmc prove` (50-digit decimals fit with room).
inline constexpr std::size_t kMaxSpecLiteralChars = 400;

struct Proof {
  std::vector<proofs::ObligationResult> results;
  Json inputs;  ///< the exact inputs the obligations were decided on (certificate_json.hpp)
};

/// Bounded strings, the law, the supported dimension and the full validation with named
/// fields before any proof work, then the spec's one deployment (deploy: designed once).
/// @throws InputError naming the field.
Deployment validated_deployment(const Json& spec, const std::string& spec_sha256);

/// The stability obligations of the deployment's law decided on its own gains rounded to
/// `scalar`, or (prove_given) on the gains of a user's file in their place.
Proof prove_deployed(const Json& spec, const Deployment& deployment, const std::string& scalar);
Proof prove_given(const Json& spec, const Deployment& deployment, const std::vector<GainsRecord>& given,
                  const std::string& scalar);

/// The records of a gains file (`imsmc design --emit-gains` format) checked against the
/// records the spec's deployment has (`expected`): the same cores, types, dimensions, modes
/// and coefficient names, every value a string holding a finite number that `scalar` holds
/// exactly, and any "decimal" rendering equal to it once rounded to `scalar`.
/// @throws InputError naming the field as "gains.<core>.<field>" (or "gains.<key>" at the top).
std::vector<GainsRecord> read_given_gains(const Json& gains, const std::vector<GainsRecord>& expected,
                                          const std::string& scalar);

/// The exact value of a spec entry ("10.1", or an integer).
proofs::Rational spec_scalar(const Json& spec, const char* key);
/// The exact value of a spec matrix as written (decimal text read exactly). @pre validated.
proofs::Matrix spec_matrix(const Json& j);

}  // namespace imsmc::oracle::detail

#endif  // IMSMC_ORACLE_SRC_PROVE_PROVE_PARTS_HPP
