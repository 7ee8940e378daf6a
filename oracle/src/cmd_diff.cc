// `imsmc diff`: differential campaign of production against reference, or --merge of shards.
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "imsmc/oracle/commands.hpp"
#include "imsmc/oracle/contract.hpp"
#include "imsmc/oracle/diff.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {

int run_diff(const DiffOptions& options) {
  CampaignSummary summary;
  if (!options.merge.empty()) {
    std::vector<CampaignSummary> parts;
    for (std::size_t i = 0; i < options.merge.size(); ++i) {
      parts.push_back(CampaignSummary::from_json(read_json_file(options.merge[i]), options.merge[i]));
    }
    summary = merge_summaries(parts);
  } else {
    if (options.cases == 0) throw InputError("out_of_range", "--cases", "must be at least 1");
    const Shard shard = parse_shard(options.shard);
    const bool tty = isatty(STDERR_FILENO) != 0;
    auto progress = [tty](std::uint64_t done, std::uint64_t total) {
      if (!tty) return;
      std::fprintf(stderr, "\rimsmc diff: %llu / %llu cases", static_cast<unsigned long long>(done),
                   static_cast<unsigned long long>(total));
      if (done == total) std::fprintf(stderr, "\n");
    };
    std::cerr << "imsmc diff: seed " << options.seed << ", " << options.cases << " cases per core, shard "
              << shard.index << "/" << shard.count << std::endl;
    summary = run_campaign(make_bindings(), options.law, options.cases, options.seed, shard, options.threads,
                           progress);
  }
  const std::string text = summary.to_json().dump(2) + "\n";
  if (!options.out_path.empty()) write_file_atomic(options.out_path, text);
  std::cout << text;
  return summary.any_mismatch() ? kExitViolation : kExitOk;
}

}  // namespace imsmc::oracle
