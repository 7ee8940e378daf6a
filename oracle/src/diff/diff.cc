// Campaign driver: sharding, threads, deterministic accumulation (summaries and merges: diff_summary.cc).
#include "imsmc/oracle/diff/diff.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <mutex>
#include <thread>

#include "imsmc/oracle/io/version_info.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {
namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Order-independent merge of one sample into a summary (the worst sample is the one with the
// largest error, ties broken by the lowest case index; the first mismatch is the lowest index).
void absorb(CoreSummary& s, std::uint64_t index, const SampleVerdict& v) {
  switch (v.verdict) {
    case Verdict::kMatch: ++s.match; break;
    case Verdict::kBoundary: ++s.boundary; break;
    case Verdict::kMismatch:
      ++s.mismatch;
      if (index < s.first_mismatch_index) {
        s.first_mismatch_index = index;
        s.first_mismatch = v.detail ? v.detail() : Json::object();
        s.first_mismatch["case"] = index;
      }
      break;
  }
  for (const auto& [name, n] : v.counts) s.counts[name] += n;
  for (const auto& [name, m] : v.maxima) s.maxima[name] = std::max(s.maxima[name], m);
  if (v.verdict != Verdict::kBoundary) s.max_error_ratio = std::max(s.max_error_ratio, v.max_error_ratio);
  if (v.verdict != Verdict::kBoundary &&
      (v.max_error_ulps > s.max_error_ulps ||
       (v.max_error_ulps == s.max_error_ulps && index < s.worst_index))) {
    s.max_error_ulps = v.max_error_ulps;
    s.worst_index = index;
    s.worst_input = v.detail ? v.detail() : Json::object();
    s.worst_input["case"] = index;
  }
}

}  // namespace

void absorb_summary(CoreSummary& into, const CoreSummary& from) {
  into.match += from.match;
  into.boundary += from.boundary;
  into.mismatch += from.mismatch;
  into.max_error_ratio = std::max(into.max_error_ratio, from.max_error_ratio);
  for (const auto& [name, n] : from.counts) into.counts[name] += n;
  for (const auto& [name, m] : from.maxima) into.maxima[name] = std::max(into.maxima[name], m);
  if (into.rigorous && from.rigorous) into.rigorous->add(*from.rigorous);
  if (from.first_mismatch_index < into.first_mismatch_index) {
    into.first_mismatch_index = from.first_mismatch_index;
    into.first_mismatch = from.first_mismatch;
  }
  if (from.worst_index != UINT64_MAX &&
      (from.max_error_ulps > into.max_error_ulps ||
       (from.max_error_ulps == into.max_error_ulps && from.worst_index < into.worst_index))) {
    into.max_error_ulps = from.max_error_ulps;
    into.worst_index = from.worst_index;
    into.worst_input = from.worst_input;
  }
}

std::uint64_t cases_for(std::uint64_t cases, std::uint64_t samples_per_case) {
  if (samples_per_case <= 1) return cases;
  return cases / samples_per_case + (cases % samples_per_case != 0 ? 1 : 0);
}

TrajectoryJudge::TrajectoryJudge(Json initial_state) : initial_state_(std::move(initial_state)) {}

void TrajectoryJudge::sample(std::uint64_t k, const SampleVerdict& v) {
  ++samples_;
  switch (v.verdict) {
    case Verdict::kMatch: ++match_; break;
    case Verdict::kBoundary: ++boundary_; break;
    case Verdict::kMismatch:
      if (mismatch_++ == 0) first_mismatch_k_ = k, first_mismatch_detail_ = v.detail;
      break;
  }
  if (v.verdict != Verdict::kBoundary) {
    max_ratio_ = std::max(max_ratio_, v.max_error_ratio);
    if (v.max_error_ulps > max_ulps_ || !worst_detail_) {  // the first judged sample, then the worst
      max_ulps_ = std::max(max_ulps_, v.max_error_ulps);
      worst_k_ = k;
      worst_detail_ = v.detail;
    }
  }
}

void TrajectoryJudge::separation(std::uint64_t k, double relative_distance, bool decisions_differ) {
  if (decisions_differ && divergences_++ == 0) first_divergence_k_ = k;
  double& phase_max = divergences_ == 0 ? max_before_divergence_ : max_after_divergence_;
  phase_max = std::max(phase_max, relative_distance);
  if (relative_distance > max_separation_ || k == 0) max_separation_ = relative_distance, max_separation_k_ = k;
  final_separation_ = relative_distance;
}

SampleVerdict TrajectoryJudge::verdict() const {
  SampleVerdict v;
  v.verdict = mismatch_ > 0 ? Verdict::kMismatch : (boundary_ > 0 ? Verdict::kBoundary : Verdict::kMatch);
  v.max_error_ulps = max_ulps_;
  v.max_error_ratio = max_ratio_;
  v.counts = {{"samples", samples_},           {"samples_match", match_},
              {"samples_boundary", boundary_}, {"samples_mismatch", mismatch_},
              {"decision_divergences", divergences_}};
  v.maxima = {{"free_run_max_separation", max_separation_},
              {"free_run_max_separation_same_decisions", max_before_divergence_}};
  v.detail = [*this] {
    Json sep{{"max_relative", max_separation_},
             {"at_k", max_separation_k_},
             {"final_relative", final_separation_},
             {"max_relative_while_decisions_agree", max_before_divergence_},
             {"decision_divergences", divergences_}};
    const std::string carried = "while the two loops take the same decisions the separation is the production's "
                                "rounding (measured state, coefficients, arithmetic) carried by the loop";
    if (divergences_ == 0) {
      sep["why"] = carried + "; they agreed at every step";
    } else {
      sep["first_divergence_k"] = first_divergence_k_;
      sep["max_relative_after_divergence"] = max_after_divergence_;
      sep["why"] = carried + " (up to step " + std::to_string(first_divergence_k_) +
                   "); there the rounding drift put a decision margin between the two states, the loops took "
                   "different branches, and a different branch changes u by a finite amount, after which the "
                   "separation is that of two stable trajectories from nearby states";
    }
    Json j{{"initial_state", initial_state_},
           {"samples", samples_},
           {"samples_match", match_},
           {"samples_boundary", boundary_},
           {"samples_mismatch", mismatch_},
           {"free_run_separation", sep}};
    if (worst_detail_) j["worst_sample"] = Json{{"k", worst_k_}, {"sample", worst_detail_()}};
    if (first_mismatch_detail_) j["first_mismatch_sample"] = Json{{"k", first_mismatch_k_}, {"sample", first_mismatch_detail_()}};
    return j;
  };
  return v;
}

CaseRng::CaseRng(std::uint64_t seed, const std::string& core, std::uint64_t index) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a of the core name
  for (unsigned char c : core) h = (h ^ c) * 0x100000001b3ULL;
  std::uint64_t x = seed ^ (h * 0x9e3779b97f4a7c15ULL);
  state_ = splitmix64(x) ^ index;
  (void)splitmix64(state_);
}

std::uint64_t CaseRng::next() { return splitmix64(state_); }

double CaseRng::uniform(double lo, double hi) {
  const double unit = static_cast<double>(next() >> 11) * 0x1p-53;
  return lo + (hi - lo) * unit;
}

std::uint64_t CaseRng::below(std::uint64_t n) { return n == 0 ? 0 : next() % n; }

std::optional<std::uint64_t> parse_decimal(std::string_view text) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

std::string quote_input(std::string_view text) {
  return "\"" + std::string(text.substr(0, 40)) + (text.size() > 40 ? "...\"" : "\"");
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const auto index = parse_decimal(std::string_view(text).substr(0, slash));
  const auto count = slash == std::string::npos ? std::nullopt : parse_decimal(std::string_view(text).substr(slash + 1));
  if (!index || !count) throw InputError("out_of_range", "--shard", "expected I/N with integers, got " + quote_input(text));
  if (*count == 0 || *index >= *count || *count > kMaxShards) {
    throw InputError("out_of_range", "--shard", "expected 0 <= I < N <= 1000000, got " + quote_input(text));
  }
  return Shard{*index, *count};
}

std::vector<const CoreBinding*> select_bindings(const std::vector<std::unique_ptr<CoreBinding>>& bindings,
                                                const std::string& law) {
  std::vector<const CoreBinding*> selected;
  for (const auto& b : bindings) {
    if (law == "all" || b->core() == law) selected.push_back(b.get());
  }
  if (selected.empty()) {
    std::string names;
    for (const auto& b : bindings) {
      if (names.find(b->core()) == std::string::npos) names += (names.empty() ? "" : ", ") + b->core();
    }
    throw InputError("out_of_range", "--law", "unknown law or core \"" + law + "\" (known: all, " + names + ")");
  }
  return selected;
}

CampaignSummary run_campaign(const std::vector<std::unique_ptr<CoreBinding>>& bindings,
                             const std::string& law, std::uint64_t cases, std::uint64_t seed,
                             Shard shard, unsigned threads,
                             const std::function<void(std::uint64_t, std::uint64_t)>& progress,
                             bool rigorous, bool budgets) {
  rigorous = rigorous || budgets;
  std::vector<const CoreBinding*> selected = select_bindings(bindings, law);
  if (budgets) {
    std::erase_if(selected, [](const CoreBinding* b) { return !b->enclosed(); });
    if (selected.empty()) {
      throw InputError("out_of_range", "--law", "\"" + law + "\" has no enclosed one-step binding: --budgets runs the one-step cores");
    }
  }
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  CampaignSummary summary;
  summary.tool_version = tool_version();
  summary.law = law;
  summary.cases = cases;
  summary.seed = seed;
  summary.shards = {shard};
  summary.rigorous = rigorous;
  summary.budgets = budgets;
  auto mine_of = [&](const CoreBinding* b) { return shard_size(cases_for(cases, b->samples_per_case()), shard); };
  std::uint64_t total = 0;
  for (const CoreBinding* b : selected) total += mine_of(b);
  std::atomic<std::uint64_t> done{0};
  for (const CoreBinding* b : selected) {
    const std::uint64_t mine = mine_of(b);
    const bool prove = rigorous && b->enclosed();
    std::vector<CoreSummary> partial(threads);
    if (prove) {
      for (CoreSummary& p : partial) p.rigorous.emplace();
    }
    std::vector<std::thread> workers;
    std::mutex error_mutex;
    std::exception_ptr error;
    for (unsigned t = 0; t < threads; ++t) {
      workers.emplace_back([&, t] {
        try {
          for (std::uint64_t k = t; k < mine; k += threads) {
            const std::uint64_t index = shard.index + k * shard.count;
            const SampleVerdict v = b->run_case(seed, index);
            if (prove) {
              partial[t].rigorous->add(index, prove_sample(b->core(), b->scalar(), v.claims()),
                                       v.verdict == Verdict::kBoundary);
            }
            absorb(partial[t], index, v);
            const std::uint64_t d = ++done;
            if (progress && t == 0 && d % 256 == 0) progress(d, total);
          }
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (!error) error = std::current_exception();
        }
      });
    }
    for (auto& w : workers) w.join();
    if (error) std::rethrow_exception(error);
    CoreSummary s;
    s.core = b->core();
    s.scalar = b->scalar();
    if (prove) s.rigorous.emplace();
    for (const CoreSummary& p : partial) absorb_summary(s, p);
    s.cases_run = mine;
    s.samples_per_case = b->samples_per_case();
    summary.results.push_back(std::move(s));
  }
  if (progress) progress(total, total);
  return summary;
}

}  // namespace imsmc::oracle
