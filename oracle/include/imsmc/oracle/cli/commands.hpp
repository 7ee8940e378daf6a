// The `imsmc` subcommands: options parsed by the CLI (oracle/app/main.cc), one run function
// per subcommand in oracle/src/cli/cmd_<name>.cc. Each returns an ExitCode (contract.hpp) and may
// throw InputError (mapped to exit 2) or anything else (exit 3).
#ifndef IMSMC_ORACLE_COMMANDS_HPP
#define IMSMC_ORACLE_COMMANDS_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "imsmc/oracle/io/spec_io.hpp"  // kDefaultDigits

namespace imsmc::oracle {

struct DesignOptions {
  std::string spec_path;
  unsigned digits = kDefaultDigits;
  std::string emit_gains;   ///< --emit-gains FILE.json (empty: none)
  std::string emit_header;  ///< --emit-header FILE.hpp (empty: none)
  std::string scalar = "double";  ///< --scalar float|double for the emitted gains
  std::string header_namespace = "imsmc_generated";  ///< --header-namespace NS of the emitted header
  std::string lang = "cpp";  ///< --lang cpp|c of the emitted header (c: for imsmc/production_c.h)
};
int run_design(const DesignOptions& options);

struct EvalOptions {
  unsigned digits = kDefaultDigits;
};
/// Reads JSON Lines from stdin, writes one JSON line per request to stdout.
int run_eval(const EvalOptions& options);

struct SimulateOptions {
  std::string scenario;  ///< a scenario name or a path to a scenario JSON file
  std::string out_dir = "out";
  std::string impl = "reference";  ///< reference | double | float
  unsigned digits = 34;
  bool force = false;  ///< --force: replace an existing --out directory imsmc did not write
};
int run_simulate(const SimulateOptions& options);

struct CheckOptions {
  std::string spec_path;
  std::string trace_path;  ///< "-": standard input
  std::string scalar = "double";
  std::string report_path;  ///< empty: report on stdout only
  std::string junit_path;   ///< --junit FILE: the verdict as JUnit XML (empty: none)
  unsigned threads = 0;     ///< 0: all hardware threads (the report does not depend on it)
  bool rigorous = false;    ///< --rigorous: also proved verdicts against the enclosures (docs/rigorous.md)
};
int run_check(const CheckOptions& options);

/// Most cases per core of one `imsmc diff` campaign (10^12: far beyond a day of one machine, so
/// a typo is refused instead of running for ever; shard anything larger).
inline constexpr std::uint64_t kMaxDiffCases = 1000000000000ULL;

/// `imsmc diff` options as given on the command line (empty: not given, the default applies);
/// run_diff validates them all before any work (exit 2).
struct DiffOptions {
  std::string law;      ///< "all" (default) or a core name
  std::string cases;    ///< 1..kMaxDiffCases, default 10000
  std::string seed;     ///< 0..2^64-1, default 1
  std::string shard;    ///< I/N, default 0/1
  std::string threads;  ///< 0..1024, default 0: all hardware threads
  std::string out_path;
  std::vector<std::string> merge;  ///< --merge A.json B.json ...
  bool allow_partial = false;      ///< --allow-partial: merge an incomplete shard set
  bool rigorous = false;           ///< --rigorous: prove every one-step sample against its enclosure
  bool budgets = false;            ///< --budgets (with --rigorous): the budget campaign
};
int run_diff(const DiffOptions& options);

struct ProveOptions {
  std::string spec_path;
  std::string scalar = "double";
  std::string recheck_path;  ///< --recheck CERT.json: re-check a certificate instead of proving
  std::string gains_path;    ///< --gains GAINS.json: prove these coefficients (or, with --recheck, match their hash)
};
int run_prove(const ProveOptions& options);

/// The largest `evidence --cases` (per core; the default is 200000, about two minutes).
inline constexpr std::uint64_t kMaxEvidenceCases = 1000000000;

struct EvidenceOptions {
  std::string out_dir = "evidence";
  std::uint64_t seed = 1;
  std::uint64_t cases = 0;  ///< 0: the default campaign size (about two minutes on 2 cores)
  bool force = false;       ///< --force: replace an existing --out directory imsmc did not write
  std::string verify_dir;   ///< --verify DIR: re-hash an existing bundle instead of building one
  std::string junit_path;   ///< --junit FILE: test results for the requirements (empty: none, all not_run)
  std::string coverage_dir; ///< --coverage DIR: DIR/coverage.json of scripts/coverage (empty: none)
  std::string pil_dir;      ///< --pil DIR: DIR/pil-report.json of scripts/pil (empty: none)
};
int run_evidence(const EvidenceOptions& options);

/// Version of the tool and of the libraries it was built with, as JSON.
int run_version();

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_COMMANDS_HPP
