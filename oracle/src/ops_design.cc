// Eval ops of the design core: zoh, care, dare, design (issue 3), and `imsmc design`'s record.
#include <stdexcept>

#include "imsmc/oracle/eval.hpp"
#include "imsmc/oracle/spec_io.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {

Json design_record(const Json& spec, const std::string& path) {
  // Validates the spec (exact decimals, named fields) before anything is computed.
  (void)read_spec<reference::MpDyn>(spec, path);
  throw std::runtime_error("design computations are not implemented yet (issue 3)");
}

void register_design_ops(EvalRegistry& registry) {
  registry["design"] = [](const Json& request) {
    return design_record(require(request, "spec"), "spec");
  };
}

}  // namespace imsmc::oracle
