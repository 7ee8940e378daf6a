// Eval op of paper 1's field orientation (docs/cli.md, "Eval ops of paper 1's general sector and
// field weakening"): foc.flux_reference {psi_rated, omega_rated, omega} -> {psi_ref}, the
// field-weakening rotor-flux reference of [P1 field weakening], at MpDyn (the --digits precision).
#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/reference/field_weakening.hpp"

namespace imsmc::oracle {
namespace {

using reference::MpDyn;

Json flux_reference_op(const Json& request) {
  reject_unknown_fields(request, {"op", "id", "psi_rated", "omega_rated", "omega"}, "");
  const MpDyn psi_rated = read_scalar<MpDyn>(require(request, "psi_rated"), "psi_rated");
  const MpDyn omega_rated = read_scalar<MpDyn>(require(request, "omega_rated"), "omega_rated");
  const MpDyn omega = read_scalar<MpDyn>(require(request, "omega"), "omega");
  return Json{{"psi_ref", write_scalar(reference::field_weakening_flux_reference(psi_rated, omega_rated, omega))}};
}

}  // namespace

void register_foc_ops(EvalRegistry& registry) { registry["foc.flux_reference"] = flux_reference_op; }

}  // namespace imsmc::oracle
