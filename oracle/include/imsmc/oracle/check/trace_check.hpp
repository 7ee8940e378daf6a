// Back-to-back checking of external controllers from recorded traces (`imsmc check`): the
// row-judging engine shared by every law (streaming, multi-threaded, deterministic), and the
// paper-2 checks: block_control traces (either mode, from the spec's `mode`) and
// flux_load_observer traces.
#ifndef IMSMC_ORACLE_CHECK_TRACE_CHECK_HPP
#define IMSMC_ORACLE_CHECK_TRACE_CHECK_HPP

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "imsmc/oracle/compare/compare.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/io/trace_csv.hpp"
#include "imsmc/oracle/rigorous/proof.hpp"

namespace imsmc::oracle {

/// How many mismatching rows a report lists (all of them are counted).
inline constexpr std::size_t kListedMismatches = 20;

/// The judgement of one trace row.
struct RowJudgement {
  Verdict verdict = Verdict::kMatch;
  double error_ulps = 0;  ///< worst output error of the row, in ulps of the declared scalar
  /// `check --rigorous`: the row against the enclosure of the deployed law (else kProvedMatch).
  rigorous::Proof proof = rigorous::Proof::kProvedMatch;
};

/// The report entries of a row: `mismatch` when its verdict is a mismatch, `proved_mismatch`
/// when its proof is one (each left null otherwise).
struct RowDetail {
  Json mismatch, proved_mismatch;
};

/// Judges one row (thread-safe: called concurrently on different rows). When `detail` is not
/// null the row is a mismatch or a proved mismatch and the judge writes its report entries
/// there: k, line, field, external and reference values (hex), tolerance, tolerance_kind,
/// tolerance_basis; for a proved mismatch the enclosure instead of the reference value.
/// May throw InputError for a malformed cell (exit 2).
using RowJudge = std::function<RowJudgement(const TraceRow& row, RowDetail* detail)>;

/// Counts of a checked trace and the first kListedMismatches mismatch entries, in file order
/// (and with --rigorous the proofs and the first kListedMismatches proved mismatches).
struct TraceTally {
  std::uint64_t match = 0, boundary = 0, mismatch = 0;
  double max_error_ulps = 0;
  std::vector<Json> mismatches;
  rigorous::ProofTally proofs;
  std::vector<Json> proved_mismatches;
};

/// Streams the rows of `reader` through `judge` in batches on `threads` threads (0: every
/// hardware thread), merging the judgements in file order: the tally, and which error is thrown
/// for a malformed trace (the first in file order), are the same for every thread count.
/// Memory is bounded by one batch of rows.
void judge_rows(TraceReader& reader, const RowJudge& judge, unsigned threads, TraceTally& tally);

/// Result of a trace check.
struct TraceCheck {
  TraceTally tally;
  /// The core(s) the trace records: the spec's law for paper 1; paper 2 "block_control",
  /// "flux_load_observer" or "block_control+flux_load_observer" (told by the header).
  std::string trace_kind;
  std::vector<std::string> used_columns;  ///< the columns the check reads
  bool rigorous = false;                  ///< each row was also judged against the enclosure
};

/// Checks a trace recorded from an external block controller and/or flux/load observer against
/// the reference at Float128. The cores are told by the header: a trace with an `omega_hat`
/// column records the flux_load_observer; a trace without one, or with an `omega_r0` column too,
/// records the block_control (both: each row is judged for both cores).
/// `scalar` is "float" or "double"; `rigorous`: also judge each row against the enclosure of the
/// deployed law (docs/rigorous.md). @throws InputError for a malformed trace (exit 2).
TraceCheck check_paper2_trace(const Json& spec, TraceReader& reader, const std::string& scalar, unsigned threads,
                              bool rigorous = false);

/// Checks the trace of `reader` against the spec's law (oracle/src/check/check_paper1.cc; paper 2
/// through check_paper2_trace): what `imsmc check` reports. `scalar` is "float" or "double";
/// `rigorous` is `check --rigorous` (the proofs of every row against the enclosure of the law at
/// the scalar's deployed coefficients, docs/rigorous.md).
/// @throws InputError for a malformed spec or trace (exit 2).
TraceCheck check_trace(const Json& spec, TraceReader& reader, const std::string& scalar, unsigned threads,
                       bool rigorous = false);

/// The JSON report of a checked trace (docs/cli.md, "check"): spec, trace, scalar, law, core,
/// rows and the counts, max_error_ulps, the listed mismatches and the ignored columns; with
/// --rigorous the `rigorous` member (the proved counts and proved mismatches).
Json check_report(const std::string& spec_path, const TraceReader& reader, const std::string& scalar,
                  const std::string& law, const TraceCheck& checked);

/// The report as JUnit XML: one testsuite for the trace, one failing testcase per listed
/// mismatch and a summary testcase (failing when any row mismatches); with --rigorous a
/// `rigorous summary` testcase (failing when any row is a proved mismatch).
std::string junit_xml(const Json& report);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_CHECK_TRACE_CHECK_HPP
