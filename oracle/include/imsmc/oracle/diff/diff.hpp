// Differential campaigns: generic drivers that do not know which law they run.
//
// A CoreBinding generates the inputs of case i deterministically from (seed, core, i), runs the
// production core and the reference at those exact inputs, and judges the sample:
//   match     every output within its tolerance (derived from the core's error budget and a
//             condition estimate computed by the reference at the same input);
//   boundary  a discrete decision (sector membership, sigma switching, saturation) has a margin
//             inside its rounding sensitivity: either branch is accepted, both are reported;
//   mismatch  anything else.
// Shards take the case indices i with i % count == index, so shards are independent jobs and
// their summaries merge to the unsharded result; threads split a shard the same way, and the
// accumulation is order-independent, so results do not depend on the thread count. A summary
// records what identifies its campaign (tool version, law selection, cases, seed) and its
// shards, so a merge can refuse shards that do not belong together (diff_summary.cc).
#ifndef IMSMC_ORACLE_DIFF_HPP
#define IMSMC_ORACLE_DIFF_HPP

#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "imsmc/oracle/compare/compare.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/rigorous/proof.hpp"

namespace imsmc::oracle {

/// What a one-step sample claims, for `diff --rigorous` (diff_rigorous.cc): the core's exact
/// inputs, every output with the tolerance the plain judgement derived (OutputCheck::production
/// and ::tolerance_abs), and the decisions the production took with their margins' rounding
/// sensitivities, in the order diff_rigorous.cc documents per core.
struct SampleClaims {
  const char* spec = nullptr;  ///< the paper spec whose deployment the production's gains come from
  std::vector<double> inputs;  ///< exact (float inputs converted to double)
  std::vector<OutputCheck> outputs;
  std::vector<bool> decisions;
  std::vector<Ref> sensitivities;
};

/// The judgement of one sample.
struct SampleVerdict {
  Verdict verdict = Verdict::kMatch;
  double max_error_ulps = 0;  ///< worst output error in ulps of the production scalar
  double max_error_ratio = 0;  ///< worst output error / its tolerance (> 1 fails)
  /// Inputs (hex floats), outputs, tolerances, margins. Built only for the samples a summary
  /// keeps (the worst and the first mismatch): hex and decimal rendering is exact and slow.
  std::function<Json()> detail;
  /// Named figures a summary accumulates order-independently: `counts` are summed (e.g. the
  /// samples of a closed-loop trajectory), `maxima` are maximised (e.g. how far a free-running
  /// production trajectory separates from the reference's).
  std::map<std::string, std::uint64_t> counts;
  std::map<std::string, double> maxima;
  /// Set by the one-step bindings (the closed loops leave it empty: not enclosed).
  std::function<SampleClaims()> claims;
};

/// A sample proved against the rigorous enclosure of the deployed law (diff_rigorous.cc).
struct RigorousSample {
  rigorous::Proof proof = rigorous::Proof::kProvedMatch;
  bool measured = false;   ///< the production took the law's branches: its outputs' errors were measured
  bool exceeded = false;   ///< some output's worst_error > its tolerance (exact comparison)
  double ratio = 0;        ///< largest worst_error / tolerance over the outputs (rounded to double)
  std::string worst_output;
};

/// Proves the `claims` of a sample of `core` at `scalar` ("float"/"double") against the
/// enclosure of the deployed law at the same inputs, the coefficients of claims.spec's deployment.
RigorousSample prove_sample(const std::string& core, const std::string& scalar, const SampleClaims& claims);

/// Per-binding counts of `diff --rigorous`.
struct RigorousSummary {
  rigorous::ProofTally proofs;
  std::uint64_t undecided_at_boundary = 0;  ///< undecided samples the plain judgement calls boundary
  std::uint64_t measured = 0, exceeded = 0;  ///< RigorousSample::measured / ::exceeded samples
  double max_budget_ratio = 0;
  std::uint64_t worst_index = UINT64_MAX;   ///< case of the largest ratio (ties: lowest)
  std::string worst_output;
  std::uint64_t first_proved_mismatch_index = UINT64_MAX;
  void add(std::uint64_t index, const RigorousSample& r, bool plain_boundary);
  void add(const RigorousSummary& other);  ///< order-independent, as absorb_summary
  Json to_json() const;
};

/// One core at one scalar, e.g. ("pr_sector_discrete", "double").
class CoreBinding {
 public:
  virtual ~CoreBinding() = default;
  virtual std::string core() const = 0;
  virtual std::string scalar() const = 0;
  /// Generates case `index` from `seed` and judges it. Must be deterministic and thread-safe.
  virtual SampleVerdict run_case(std::uint64_t seed, std::uint64_t index) const = 0;
  /// One-step comparisons a case makes (a closed-loop trajectory of K steps makes K). A campaign
  /// of N cases runs ceil(N / samples_per_case()) cases of this binding, so that every binding
  /// costs about the same and the cost stays linear in N.
  virtual std::uint64_t samples_per_case() const { return 1; }
  /// Its samples carry SampleVerdict::claims (diff --rigorous judges them against enclosures).
  virtual bool enclosed() const { return false; }
};

/// Cases a campaign of `cases` runs for a binding with `samples_per_case` samples per case.
std::uint64_t cases_for(std::uint64_t cases, std::uint64_t samples_per_case);

/// Folds the one-step verdicts along a closed-loop trajectory (production in the loop, the
/// reference evaluated at each production state) and the separation of the free-running
/// production and reference trajectories into one case verdict: mismatch if any sample
/// mismatches, else boundary if any sample is a boundary sample, else match. Counts
/// `samples`, `samples_match`, `samples_boundary`, `samples_mismatch`, `decision_divergences`;
/// maxima `free_run_max_separation` (the largest distance between the two states over the
/// horizon, in the state scale the binding states: paper 1 the initial |x|_inf floored at 1e-3,
/// paper 2 per-component scales) and `free_run_max_separation_same_decisions` (the same
/// before the loops' decisions first differ: the part that is rounding carried by the loop).
class TrajectoryJudge {
 public:
  /// `initial_state`: the case's initial state (hex floats), for the detail.
  explicit TrajectoryJudge(Json initial_state);
  /// The one-step verdict of the production's output at step k.
  void sample(std::uint64_t k, const SampleVerdict& v);
  /// Free-running trajectories at step k: their relative distance, and whether the two loops took
  /// different discrete decisions (sector, sigma, saturation) at this step.
  void separation(std::uint64_t k, double relative_distance, bool decisions_differ);
  SampleVerdict verdict() const;

 private:
  Json initial_state_;
  std::uint64_t samples_ = 0, match_ = 0, boundary_ = 0, mismatch_ = 0;
  double max_ulps_ = 0, max_ratio_ = 0;
  std::uint64_t worst_k_ = 0, first_mismatch_k_ = UINT64_MAX;
  std::function<Json()> worst_detail_, first_mismatch_detail_;
  double max_separation_ = 0, final_separation_ = 0;
  double max_before_divergence_ = 0, max_after_divergence_ = 0;
  std::uint64_t max_separation_k_ = 0, divergences_ = 0, first_divergence_k_ = UINT64_MAX;
};

/// Fills max_error_ulps / max_error_ratio of a verdict from its output checks.
template <typename Checks>
void take_worst(SampleVerdict& v, const Checks& checks) {
  for (const auto& c : checks) {
    v.max_error_ulps = std::max(v.max_error_ulps, c.error_ulps);
    if (c.tolerance_ulps > 0) v.max_error_ratio = std::max(v.max_error_ratio, c.error_ulps / c.tolerance_ulps);
  }
}

/// The one-step verdict of a sample from its output checks (classify: match, boundary or
/// mismatch), with its worst errors filled: every binding judges its outputs the same way.
/// `status_ok`: the production's status is one the sample accepts; `decision_near_boundary`: a
/// decision margin lies within its sensitivity; `same_branch`: production and reference took the
/// same discrete decisions.
template <typename Checks>
SampleVerdict verdict_of(const Checks& checks, bool status_ok, bool decision_near_boundary, bool same_branch) {
  SampleVerdict v;
  bool ok = status_ok;
  for (const auto& c : checks) ok = ok && c.ok;
  take_worst(v, checks);
  v.verdict = classify(ok, decision_near_boundary, same_branch);
  return v;
}

/// The output checks as one JSON object keyed by output name (a sample detail's "outputs").
template <typename Checks>
Json checks_json(const Checks& checks) {
  Json outputs = Json::object();
  for (const auto& c : checks) outputs[c.name] = c.to_json();
  return outputs;
}

/// What the detail of every one-step sample with a discrete decision reports: "outputs" (the
/// checks), "status" (the production's) and the branch each side took, as "production_<branch>"
/// and "reference_<branch>". The binding adds its inputs and decision margins.
template <typename Checks, typename Production, typename Reference>
Json branch_detail(const Checks& checks, const std::string& branch, const Production& production_branch,
                   const Reference& reference_branch, const std::string& status) {
  return Json{{"outputs", checks_json(checks)},
              {"production_" + branch, production_branch},
              {"reference_" + branch, reference_branch},
              {"status", status}};
}

/// The PR-sector bindings (diff_pr_sector.cc). A deliberately wrong production for the tests
/// (every coefficient moved by some ulps) is made by the overloads in the non-installed header
/// oracle/src/diff/fault_injection.hpp.
std::unique_ptr<CoreBinding> make_pr_sector_discrete_binding(bool single_precision);
std::unique_ptr<CoreBinding> make_pr_sector_continuous_binding(bool single_precision);

/// Closed-loop trajectory bindings of the PR-sector laws ("closed_loop/pr_sector_discrete",
/// "closed_loop/pr_sector_continuous"; diff_pr_sector.cc): production in the loop on the design
/// model, the reference judging each production step, and the free-running separation.
std::unique_ptr<CoreBinding> make_closed_loop_sector_binding(bool discrete, bool single_precision);

/// Every binding, in a fixed order (registered in oracle/src/diff/diff_bindings.cc).
std::vector<std::unique_ptr<CoreBinding>> make_bindings();

struct Shard {
  std::uint64_t index = 0;
  std::uint64_t count = 1;
};
/// The value of a decimal integer spelt with digits only (no sign, blank or suffix), or nullopt
/// when `text` is not one or does not fit 64 bits.
std::optional<std::uint64_t> parse_decimal(std::string_view text);
/// `text` in quotes for a message, cut after 40 characters.
std::string quote_input(std::string_view text);

/// Most shards of one campaign (a merge lists the missing ones; batch schedulers cap job arrays lower).
inline constexpr std::uint64_t kMaxShards = 1000000;
/// Parses "I/N" with 0 <= I < N <= kMaxShards. @throws InputError("out_of_range", "--shard", ...)
Shard parse_shard(const std::string& text);

/// Per-binding counts of a (sharded) campaign.
struct CoreSummary {
  std::string core, scalar;
  std::uint64_t match = 0, boundary = 0, mismatch = 0;
  double max_error_ulps = 0;
  double max_error_ratio = 0;  ///< worst error/tolerance over match and mismatch samples
  std::uint64_t worst_index = UINT64_MAX;  ///< case index of the worst sample (ties: lowest)
  Json worst_input = nullptr;
  std::uint64_t first_mismatch_index = UINT64_MAX;
  Json first_mismatch = nullptr;
  std::uint64_t cases_run = 0;         ///< cases of this binding (cases_for of the campaign)
  std::uint64_t samples_per_case = 1;
  std::map<std::string, std::uint64_t> counts;  ///< summed SampleVerdict::counts
  std::map<std::string, double> maxima;         ///< maximised SampleVerdict::maxima
  std::optional<RigorousSummary> rigorous;      ///< a --rigorous campaign's, for an enclosed binding
};

/// The value of the summary's "format" member: marks a file as a diff summary.
inline constexpr const char* kSummaryFormat = "imsmc diff summary";

struct CampaignSummary {
  std::string tool_version;  ///< tool_version() of the run (merges require equal versions)
  std::string law = "all";   ///< the law selection (--law) that chose the bindings
  std::uint64_t cases = 0, seed = 0;
  std::vector<Shard> shards;  ///< shards covered (one after a run, several after a merge)
  std::vector<std::uint64_t> missing_shards;  ///< shard indices a partial merge lacks
  std::vector<CoreSummary> results;
  bool rigorous = false;  ///< diff --rigorous: enclosed bindings carry CoreSummary::rigorous
  bool budgets = false;   ///< diff --rigorous --budgets: the budget campaign (enclosed bindings only)
  bool partial() const { return !missing_shards.empty(); }
  bool any_mismatch() const;  ///< a plain mismatch, or (rigorous) a proved mismatch
  /// The budget campaign fails: some output's production error exceeds its budget.
  bool any_budget_exceeded() const;
  /// Everything but "shards" (and "partial"/"missing_shards") is the same for a run and for the
  /// merge of all its shards, byte for byte once dumped.
  Json to_json() const;
  /// Reads a summary written by to_json(), also from a DOM of parse_json_exact (numbers given
  /// as strings holding their lexeme). `source` (a file name) prefixes every message.
  /// @throws InputError naming `source` and the member ("results[2].match") when a member is
  ///         missing, unknown, of the wrong type, or the counts do not add up.
  static CampaignSummary from_json(const Json& j, const std::string& source);
};

/// Reads a summary file. Floats are kept as doubles (they were doubles when written, and the
/// writer's shortest round-trip form reads back to the same double), so the opaque sample
/// details re-dump byte for byte. At most kMaxJsonTextBytes.
/// @throws InputError("io_error"|"too_large"|"invalid_utf8"|"invalid_json"|"duplicate_key"|"out_of_range", path, ...)
Json read_summary_file(const std::string& path);
/// The text of a summary file parsed as read_summary_file does; `source` names it in errors.
Json parse_summary_text(const std::string& text, const std::string& source);

/// The bindings `law` selects ("all" or a core name), in their fixed order.
/// @throws InputError("out_of_range", "--law", ...) listing the known names when none matches.
std::vector<const CoreBinding*> select_bindings(const std::vector<std::unique_ptr<CoreBinding>>& bindings,
                                                const std::string& law);

/// Runs `cases` cases of each selected binding (law "all" or a core name) on this shard with
/// `threads` workers (0: hardware concurrency). `progress` (may be empty) gets (done, total).
/// `rigorous`: every sample of an enclosed binding is also proved (prove_sample); `budgets`
/// (implies rigorous): the budget campaign, of the enclosed bindings only.
/// @throws InputError("out_of_range", "--law", ...) when `budgets` selects no enclosed binding.
CampaignSummary run_campaign(const std::vector<std::unique_ptr<CoreBinding>>& bindings,
                             const std::string& law, std::uint64_t cases, std::uint64_t seed,
                             Shard shard, unsigned threads,
                             const std::function<void(std::uint64_t, std::uint64_t)>& progress,
                             bool rigorous = false, bool budgets = false);

/// Combines the summaries of one campaign's shards. They must agree on tool version, law
/// selection, cases, seed, shard count and bindings, and be disjoint; `names[i]` (default
/// "--merge[i]") names part i in messages. A shard set that is not complete is an error unless
/// `allow_partial`, when the result lists `missing_shards`.
/// @throws InputError("incompatible_summaries"|"duplicate_shard"|"incomplete_shards", name, ...)
CampaignSummary merge_summaries(const std::vector<CampaignSummary>& parts, const std::vector<std::string>& names = {},
                                bool allow_partial = false);

/// Case indices of `shard` below `n`: shard.index, shard.index + count, ...
constexpr std::uint64_t shard_size(std::uint64_t n, Shard shard) {
  return n > shard.index ? (n - shard.index - 1) / shard.count + 1 : 0;
}

/// Adds the samples of `from` to `into` (same binding, disjoint case indices): counts summed,
/// maxima maximised, the worst sample the larger error (ties: lower index), the first mismatch
/// the lower index. Order-independent, so any grouping of the cases gives the same summary.
void absorb_summary(CoreSummary& into, const CoreSummary& from);

/// A 64-bit generator seeded from (seed, core name, case index): splitmix64 over a hash, so a
/// case is reproducible on its own (`imsmc diff --cases 1 ...` replays nothing else).
class CaseRng {
 public:
  CaseRng(std::uint64_t seed, const std::string& core, std::uint64_t index);
  std::uint64_t next();
  /// Uniform double in [lo, hi] on a 2^-53 grid.
  double uniform(double lo, double hi);
  /// Integer in [0, n).
  std::uint64_t below(std::uint64_t n);

 private:
  std::uint64_t state_;
};

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_DIFF_HPP
