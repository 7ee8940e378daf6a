// The re-check of a certificate's "gains" section (not installed): the deployed.* obligation
// ids the law requires and their checker, used by recheck_certificate (certificate_recheck.cc).
#ifndef IMSMC_PROOFS_SRC_DEPLOYED_RECHECK_HPP
#define IMSMC_PROOFS_SRC_DEPLOYED_RECHECK_HPP

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "imsmc/proofs/certificate_json.hpp"

namespace imsmc::proofs::detail {

struct DeployedCheck {
  std::vector<std::string> ids;                        ///< deployed.<core>.<field>, emission order
  std::function<bool(const nlohmann::json&)> check;  ///< re-decides one deployed.* obligation
};

/// Reads certificate["gains"] (deployed_from_json) and reports in `report.inputs` a scalar that
/// is not the certificate's, a given value the scalar cannot hold, a stability input that is
/// not the given coefficient it must be, and block-control spec values (Rr, Lr, T) that differ
/// from the inputs'. @throws InputError naming the field for a malformed section.
DeployedCheck deployed_checker(const nlohmann::json& certificate, const std::string& kind,
                               const std::string& scalar, RecheckReport& report);

}  // namespace imsmc::proofs::detail

#endif  // IMSMC_PROOFS_SRC_DEPLOYED_RECHECK_HPP
