// Proved verdicts of trace rows (`imsmc check --rigorous`, docs/rigorous.md "Proved verdicts:
// check --rigorous"): one row of a trace judged against the rigorous enclosure of the deployed
// law at the declared scalar's gains, with the tolerance and the decision sensitivity the plain
// check derives for that row. Private to the check room; the verdict rules are
// imsmc/oracle/rigorous/proof.hpp's.
#ifndef IMSMC_ORACLE_CHECK_ROW_PROOF_HPP
#define IMSMC_ORACLE_CHECK_ROW_PROOF_HPP

#include <array>
#include <string>
#include <vector>

#include "imsmc/oracle/check/trace_check.hpp"
#include "imsmc/oracle/rigorous/deployed.hpp"
#include "imsmc/oracle/rigorous/enclosure.hpp"
#include "imsmc/oracle/rigorous/proof.hpp"

namespace imsmc::oracle::row_proof {

/// The deployed coefficients of `core` at the scalar of the trace ("float" or "double"), at the
/// default working precision (the values `imsmc design --emit-gains` writes).
/// @throws InputError for a spec that does not deploy.
rigorous::DeployedCoefficients gains(const Json& spec, const std::string& scalar, Core core);

/// One row of a PR-sector trace, with the plain check's tolerance of u and sensitivity of the
/// sector decision (both at Float128, converted exactly).
struct SectorRow {
  std::vector<double> x;
  int sigma_prev = 0, sigma_ext = 0;  ///< the recorded sigma_prev (continuous, discrete with alpha), sigma (continuous)
  double u_ext = 0;
  Ref tol_u = 0, sensitivity = 0;
};

/// pr_sector_discrete (the printed law, or with alpha's hysteresis) or pr_sector_continuous. When `entry` is
/// not null and the row is a proved mismatch, writes its report entry (without k and line).
rigorous::Proof prove_sector(const rigorous::DeployedCoefficients& g, bool continuous, const SectorRow& row,
                             Json* entry);

/// One row of a block_control trace: the inputs, the external u, the plain check's tolerances of
/// u (of the branch the plain check judged), its saturation sensitivity, and the branch the row
/// took (the one whose reference value its u is closer to).
struct BlockRow {
  rigorous::BlockInput in;
  std::array<double, 2> u_ext{};
  std::array<Ref, 2> tol{};
  Ref sensitivity = 0;
  bool external_saturated = false;
};

rigorous::Proof prove_block_control(const rigorous::DeployedCoefficients& g, const BlockRow& row, Json* entry);

/// One row of a flux_load_observer trace: the inputs, the four external outputs
/// (omega_hat_next, TL_hat_next, psi_hat_alpha_next, psi_hat_beta_next) and their tolerances.
struct ObserverRow {
  rigorous::ObserverInput in;
  std::array<double, 4> next{};
  std::array<Ref, 4> tol{};
};

rigorous::Proof prove_observer(const rigorous::DeployedCoefficients& g, const ObserverRow& row, Json* entry);

/// The report's `rigorous` member: the counts, what a proved verdict proves, the listed proved
/// mismatches.
Json rigorous_report(const TraceTally& tally, const std::string& scalar);

}  // namespace imsmc::oracle::row_proof

#endif  // IMSMC_ORACLE_CHECK_ROW_PROOF_HPP
