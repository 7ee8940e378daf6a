// `imsmc diff`: differential campaign of production against reference, or --merge of shards.
// Every option and the output location are checked before any work, so a typo costs nothing.
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "imsmc/oracle/cli/commands.hpp"
#include "imsmc/oracle/diff/diff.hpp"
#include "imsmc/oracle/io/contract.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {
namespace {

constexpr std::uint64_t kMaxThreads = 1024;

// `text` (empty: `fallback`) as an integer in [lo, hi]; `range` says which in the message.
std::uint64_t bounded_option(const std::string& text, const char* field, std::uint64_t fallback, std::uint64_t lo,
                             std::uint64_t hi, const std::string& range) {
  if (text.empty()) return fallback;
  const auto v = parse_decimal(text);
  if (!v || *v < lo || *v > hi) throw InputError("out_of_range", field, "expected " + range + ", got " + quote_input(text));
  return *v;
}

CampaignSummary merge_files(const DiffOptions& options) {
  const std::pair<const char*, const std::string*> run_only[] = {{"--law", &options.law},
                                                                   {"--cases", &options.cases},
                                                                   {"--seed", &options.seed},
                                                                   {"--shard", &options.shard},
                                                                   {"--threads", &options.threads}};
  for (const auto& [field, value] : run_only) {
    if (!value->empty()) throw InputError("usage", field, "applies to a campaign run, not to --merge (the shards record it)");
  }
  if (options.rigorous || options.budgets) {
    throw InputError("usage", options.rigorous ? "--rigorous" : "--budgets",
                     "applies to a campaign run, not to --merge (the shards record it)");
  }
  std::vector<CampaignSummary> parts;
  for (const std::string& path : options.merge) parts.push_back(CampaignSummary::from_json(read_summary_file(path), path));
  CampaignSummary merged = merge_summaries(parts, options.merge, options.allow_partial);
  if (merged.partial()) {
    std::cerr << "imsmc diff: partial merge: " << merged.missing_shards.size() << " of "
              << merged.shards.front().count << " shards missing (listed in missing_shards)" << std::endl;
  }
  return merged;
}

CampaignSummary run_shard(const DiffOptions& options) {
  if (options.allow_partial) throw InputError("usage", "--allow-partial", "applies only to --merge");
  if (options.budgets && !options.rigorous) {
    throw InputError("usage", "--budgets", "needs --rigorous (the budgets are judged against the enclosures)");
  }
  const std::uint64_t cases = bounded_option(options.cases, "--cases", 10000, 1, kMaxDiffCases,
                                             "a number of cases per core from 1 to 10^12 (1000000000000)");
  const std::uint64_t seed = bounded_option(options.seed, "--seed", 1, 0, UINT64_MAX, "an integer from 0 to 2^64 - 1");
  const unsigned threads = static_cast<unsigned>(
      bounded_option(options.threads, "--threads", 0, 0, kMaxThreads, "0 (all cores) to 1024 worker threads"));
  const Shard shard = parse_shard(options.shard.empty() ? "0/1" : options.shard);
  const std::string law = options.law.empty() ? "all" : options.law;
  const auto bindings = make_bindings();
  (void)select_bindings(bindings, law);  // an unknown law is refused before the banner
  if (options.budgets) {
    (void)run_campaign(bindings, law, 0, seed, shard, 1, {}, true, true);  // a law with no enclosed core, likewise
  }
  if (!options.out_path.empty()) resolve_output_file(options.out_path, "--out");

  const bool tty = isatty(STDERR_FILENO) != 0;
  auto progress = [tty](std::uint64_t done, std::uint64_t total) {
    if (!tty) return;
    std::fprintf(stderr, "\rimsmc diff: %llu / %llu cases", static_cast<unsigned long long>(done),
                 static_cast<unsigned long long>(total));
    if (done == total) std::fprintf(stderr, "\n");
  };
  std::cerr << "imsmc diff: law " << law << ", seed " << seed << ", " << cases << " cases per core, shard "
            << shard.index << "/" << shard.count
            << (options.budgets ? ", budget campaign" : options.rigorous ? ", rigorous" : "") << std::endl;
  return run_campaign(bindings, law, cases, seed, shard, threads, progress, options.rigorous, options.budgets);
}

// A proved mismatch is a proof, not a suspicion: the production output lies outside its error
// budget at every point of the enclosure of the exact deployed law (or took a certain decision
// beyond its rounding sensitivity), so the production code or its stated budget is wrong.
void report_proved_mismatches(const CampaignSummary& summary) {
  for (const CoreSummary& c : summary.results) {
    if (!c.rigorous || c.rigorous->proofs.proved_mismatch == 0) continue;
    std::cerr << "imsmc diff: " << c.core << " " << c.scalar << ": " << c.rigorous->proofs.proved_mismatch
              << " proved mismatches (first: case " << c.rigorous->first_proved_mismatch_index
              << "): a proof of a defect in the production code or in its error budget" << std::endl;
  }
}

}  // namespace

int run_diff(const DiffOptions& options) {
  if (!options.merge.empty() && !options.out_path.empty()) resolve_output_file(options.out_path, "--out");
  const CampaignSummary summary = options.merge.empty() ? run_shard(options) : merge_files(options);
  const std::string text = summary.to_json().dump(2) + "\n";
  if (!options.out_path.empty()) write_file_atomic(options.out_path, text);
  std::cout << text;
  report_proved_mismatches(summary);
  const bool failed = summary.any_mismatch() || (summary.budgets && summary.any_budget_exceeded());
  return failed ? kExitViolation : kExitOk;
}

}  // namespace imsmc::oracle
