// Differential bindings of the paper-2 cores (oracle/src/diff/diff_paper2.cc): production
// BlockControl (both modes, alternately), FluxLoadObserver and MotorDiscrete at float and double
// against the reference at Float128, with the production's rounded deployment gains.
#ifndef IMSMC_ORACLE_DIFF_PAPER2_HPP
#define IMSMC_ORACLE_DIFF_PAPER2_HPP

#include <memory>
#include <vector>

#include "imsmc/oracle/compare/compare.hpp"
#include "imsmc/oracle/compare/paper2_budget.hpp"
#include "imsmc/oracle/diff/diff.hpp"
#include "imsmc/reference/block_control.hpp"

namespace imsmc::oracle {

/// Which deployment coefficient a deliberately wrong production has moved (tests only).
enum class Paper2Perturbation { kNone, kC1, kInvC1, kA };

/// `perturb_ulps` != 0 moves the coefficient `which` by that many ulps of F in the production's
/// gains (the reference and the tolerances are unchanged): the oracle must report mismatches.
std::unique_ptr<CoreBinding> make_block_control_binding(bool single_precision, int perturb_ulps = 0,
                                                        Paper2Perturbation which = Paper2Perturbation::kInvC1);
std::unique_ptr<CoreBinding> make_flux_load_observer_binding(bool single_precision, int perturb_ulps = 0,
                                                             Paper2Perturbation which = Paper2Perturbation::kC1);
std::unique_ptr<CoreBinding> make_motor_discrete_binding(bool single_precision, int perturb_ulps = 0,
                                                         Paper2Perturbation which = Paper2Perturbation::kC1);

/// Closed-loop trajectory binding of the block control (core "closed_loop/block_control" in
/// full-state mode, "closed_loop/block_control_observer" in observer mode, with the production
/// FluxLoadObserver in the loop): the production on the paper-2 discrete plant (Float128) under
/// the references and load of [P2 scenario], every step judged by the one-step judgement at the
/// production's exact inputs, and the separation from a free-running Float128 reference loop.
/// samples_per_case() = 500 steps (0.5 s at T = 1 ms). `perturb_ulps`/`which` move a block
/// control coefficient as for make_block_control_binding (the observer is left exact).
std::unique_ptr<CoreBinding> make_closed_loop_block_control_binding(bool observer_mode, bool single_precision,
                                                                    int perturb_ulps = 0,
                                                                    Paper2Perturbation which = Paper2Perturbation::kInvC1);

/// Appends the ten paper-2 bindings (block_control, flux_load_observer, motor_discrete,
/// closed_loop/block_control, closed_loop/block_control_observer; float then double each) to the
/// registry.
void add_paper2_bindings(std::vector<std::unique_ptr<CoreBinding>>& bindings);

/// Exact (Float128) paper-2 coefficients of the built-in reference design kPaper2BlockControlSpec
/// (deployment records at 50 digits).
const budget::Paper2Coefficients& paper2_reference_coefficients();

/// The reference block-control step (at the spec's mode) at the inputs of a budget point: the
/// one conversion of campaign and trace-check inputs to the reference's types.
/// @throws InputError("singular_flux", ...) where the law is undefined (|Psi| = 0).
reference::BlockControlStep<Ref> reference_block_control_step(const reference::BlockControlSpec<Ref>& spec,
                                                              const reference::Paper2Constants<Ref>& constants,
                                                              const budget::BlockControlPoint& p);

/// Exact (Float128) paper-2 coefficients of a block_control spec (deployment records at 50 digits).
/// @throws InputError naming the invalid spec field.
budget::Paper2Coefficients paper2_coefficients(const Json& block_control_spec);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_DIFF_PAPER2_HPP
