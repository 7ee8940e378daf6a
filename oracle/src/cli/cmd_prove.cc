// `imsmc prove SPEC.json [--scalar float|double] [--gains GAINS.json]` and
// `imsmc prove --recheck CERT.json [--gains GAINS.json]`:
// options in, one library call (oracle/prove/prove.hpp), the exit code out.
#include <iostream>

#include "imsmc/oracle/cli/commands.hpp"
#include "imsmc/oracle/io/contract.hpp"
#include "imsmc/oracle/io/sha256.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/oracle/prove/prove.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {

int run_prove(const ProveOptions& options) {
  if (!options.recheck_path.empty()) {
    const std::string gains_sha256 = options.gains_path.empty() ? "" : read_gains_file(options.gains_path).sha256;
    Json report = recheck_report(read_json_file(options.recheck_path), gains_sha256);
    report["certificate_sha256"] = sha256_file(options.recheck_path);
    std::cout << report.dump(2) << std::endl;
    return report["rechecked"].get<bool>() ? kExitOk : kExitViolation;
  }
  if (options.spec_path.empty()) throw InputError("usage", "SPEC", "give a spec file, or --recheck CERT.json");
  reference::ScopedDigits digits(kDefaultDigits);
  const Json spec = read_json_file(options.spec_path);
  const std::string spec_sha256 = sha256_file(options.spec_path);
  Json certificate;
  if (options.gains_path.empty()) {
    certificate = prove_certificate(spec, spec_sha256, options.scalar);
  } else {
    const GainsFile gains = read_gains_file(options.gains_path);
    certificate = prove_gains_certificate(spec, spec_sha256, gains.json, gains.sha256, options.scalar);
  }
  std::cout << certificate.dump(2) << std::endl;
  return certificate["all_proved"].get<bool>() ? kExitOk : kExitViolation;
}

}  // namespace imsmc::oracle
