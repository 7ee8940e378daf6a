// `imsmc prove SPEC.json [--scalar float|double]` and `imsmc prove --recheck CERT.json`:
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
    Json report = recheck_report(read_json_file(options.recheck_path));
    report["certificate_sha256"] = sha256_file(options.recheck_path);
    std::cout << report.dump(2) << std::endl;
    return report["rechecked"].get<bool>() ? kExitOk : kExitViolation;
  }
  if (options.spec_path.empty()) throw InputError("usage", "SPEC", "give a spec file, or --recheck CERT.json");
  reference::ScopedDigits digits(kDefaultDigits);
  const Json certificate = prove_certificate(read_json_file(options.spec_path), sha256_file(options.spec_path),
                                             options.scalar);
  std::cout << certificate.dump(2) << std::endl;
  return certificate["all_proved"].get<bool>() ? kExitOk : kExitViolation;
}

}  // namespace imsmc::oracle
