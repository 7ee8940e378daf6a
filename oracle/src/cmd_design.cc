// `imsmc design SPEC.json [--digits N] [--emit-gains F --emit-header F --scalar S]`.
#include <iostream>

#include "imsmc/oracle/commands.hpp"
#include "imsmc/oracle/contract.hpp"
#include "imsmc/oracle/eval.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::oracle {

int run_design(const DesignOptions& options) {
  reference::ScopedDigits digits(options.digits);
  const Json spec = read_json_file(options.spec_path);
  const Json record = design_record(spec, "");
  if (!options.emit_gains.empty() || !options.emit_header.empty()) {
    throw InputError("not_implemented", "--emit-gains", "deployment gains are not available yet (issue 6)");
  }
  std::cout << record.dump(2) << std::endl;
  return kExitOk;
}

}  // namespace imsmc::oracle
