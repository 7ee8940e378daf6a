// `imsmc design SPEC.json [--digits N] [--emit-gains F.json] [--emit-header F.hpp] [--scalar S]
//  [--header-namespace NS] [--lang cpp|c]`.
#include <fstream>
#include <iostream>
#include <sstream>

#include "imsmc/oracle/cli/commands.hpp"
#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/deploy/gains_header_c.hpp"
#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/oracle/io/contract.hpp"
#include "imsmc/oracle/io/sha256.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::oracle {

int run_design(const DesignOptions& options) {
  // Every output is checked before the design work: a run that cannot deliver fails first.
  if (!options.emit_gains.empty()) resolve_output_file(options.emit_gains, "--emit-gains");
  if (!options.emit_header.empty()) {
    resolve_output_file(options.emit_header, "--emit-header");
    header_namespace_parts(options.header_namespace);
  }
  reference::ScopedDigits digits(options.digits);
  const Json spec = read_json_file(options.spec_path);
  if (options.emit_gains.empty() && options.emit_header.empty()) {
    std::cout << design_record(spec, "").dump(2) << std::endl;  // designed once, nothing deployed
    return kExitOk;
  }
  // The hash is of the spec file's bytes: what a reviewer can recompute with sha256sum. The
  // spec is designed once: the record printed is the deployment's design.
  const std::string spec_sha256 = sha256_file(options.spec_path);
  const Deployment deployment = deploy(spec, spec_sha256);
  const Json record = design_record(deployment.design);
  const std::vector<GainsRecord>& records = deployment.records;
  // Both texts are formed before either file is written, so a failure leaves neither.
  const std::string gains = gains_json(records, options.scalar, spec_sha256).dump(2) + "\n";
  const std::string header = options.lang == "c"
                                 ? gains_header_c(records, options.scalar, spec_sha256, options.header_namespace)
                                 : gains_header(records, options.scalar, spec_sha256, options.header_namespace);
  if (!options.emit_gains.empty()) write_file_atomic(options.emit_gains, gains);
  if (!options.emit_header.empty()) write_file_atomic(options.emit_header, header);
  std::cout << record.dump(2) << std::endl;
  return kExitOk;
}

}  // namespace imsmc::oracle
