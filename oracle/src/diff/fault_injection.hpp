// Test-only fault injection (not installed): bindings whose production runs on deliberately
// wrong gains, every deployed coefficient moved by `gain_perturbation_ulps` ulps, so that the
// tests show the oracle detects a wrong production (docs/testing.md). Tests reach this header
// through the include directory oracle/src (imsmc_add_test ... PRIVATE_ORACLE).
#ifndef IMSMC_ORACLE_DIFF_FAULT_INJECTION_HPP
#define IMSMC_ORACLE_DIFF_FAULT_INJECTION_HPP

#include <memory>

#include "imsmc/oracle/diff/diff.hpp"

namespace imsmc::oracle {

std::unique_ptr<CoreBinding> make_pr_sector_discrete_binding(bool single_precision, int gain_perturbation_ulps);
std::unique_ptr<CoreBinding> make_pr_sector_continuous_binding(bool single_precision, int gain_perturbation_ulps);
std::unique_ptr<CoreBinding> make_closed_loop_sector_binding(bool discrete, bool single_precision,
                                                            int gain_perturbation_ulps);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_DIFF_FAULT_INJECTION_HPP
