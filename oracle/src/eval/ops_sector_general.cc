// Eval op of paper 1's general PR-sliding sector ([P1 (11)-(24)]; docs/cli.md, "The eval ops of
// the general sector and of field weakening"): sector.general {A, P, R [, x]} -> {Omega,
// eigenvalues, P1, P2 [, s2, delta2, in_sector]}, at MpDyn (the --digits precision).
#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/reference/general_sector.hpp"

namespace imsmc::oracle {
namespace {

using reference::MpDyn;

Json general_sector_op(const Json& request) {
  reject_unknown_fields(request, {"op", "id", "A", "P", "R", "x"}, "");
  const auto A = read_matrix<MpDyn>(require(request, "A"), "A");
  const auto P = read_matrix<MpDyn>(require(request, "P"), "P");
  const auto R = read_matrix<MpDyn>(require(request, "R"), "R");
  const auto sector = reference::general_sector(A, P, R);
  Json out{{"Omega", write_matrix(sector.Omega)},
           {"eigenvalues", write_vector(sector.eigenvalues)},
           {"P1", write_matrix(sector.P1)},
           {"P2", write_matrix(sector.P2)}};
  if (const Json* x = optional(request, "x")) {
    const auto point = reference::general_sector_point(sector, read_vector<MpDyn>(*x, "x"));
    out["s2"] = write_scalar(point.s2);
    out["delta2"] = write_scalar(point.delta2);
    out["in_sector"] = point.in_sector;
  }
  return out;
}

}  // namespace

void register_sector_general_ops(EvalRegistry& registry) { registry["sector.general"] = general_sector_op; }

}  // namespace imsmc::oracle
