// `imsmc check --spec SPEC --trace TRACE.csv|- [--scalar double|float] [--report FILE] [--junit FILE]
// [--threads N] [--rigorous]`: back-to-back check of an external controller from a recorded trace
// (docs/cli.md, "check"; the judging is in oracle/src/check/).
#include <iostream>

#include "imsmc/oracle/check/trace_check.hpp"
#include "imsmc/oracle/cli/commands.hpp"
#include "imsmc/oracle/io/contract.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/oracle/io/trace_csv.hpp"

namespace imsmc::oracle {

int run_check(const CheckOptions& options) {
  const Json spec = read_json_file(options.spec_path);
  const Law law = read_law(spec);
  TraceReader reader(options.trace_path);
  const TraceCheck checked = check_trace(spec, reader, options.scalar, options.threads, options.rigorous);
  const Json report = check_report(options.spec_path, reader, options.scalar, law_name(law), checked);
  const std::string text = report.dump(2) + "\n";
  if (!options.report_path.empty()) write_file_atomic(options.report_path, text);
  if (!options.junit_path.empty()) write_file_atomic(options.junit_path, junit_xml(report));
  std::cout << text;
  if (const std::uint64_t proved = checked.tally.proofs.proved_mismatch; proved > 0) {
    // Outside its tolerance at every point of the enclosure of the exact deployed law (or a
    // certain decision beyond its rounding sensitivity): a proof, not a suspicion.
    const Json& first = checked.tally.proved_mismatches.front();
    std::cerr << "imsmc check: " << proved << " proved mismatches (first: k=" << first["k"].dump() << ", line "
              << first["line"].dump() << "): a proof of a defect in the controller or in its stated tolerance"
              << std::endl;
  }
  const bool violation = checked.tally.mismatch > 0 || checked.tally.proofs.proved_mismatch > 0;
  return violation ? kExitViolation : kExitOk;
}

}  // namespace imsmc::oracle
