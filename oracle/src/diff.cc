// Campaign driver: sharding, threads, deterministic accumulation, merging.
#include "imsmc/oracle/diff.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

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

void absorb_summary(CoreSummary& into, const CoreSummary& from) {
  into.match += from.match;
  into.boundary += from.boundary;
  into.mismatch += from.mismatch;
  into.max_error_ratio = std::max(into.max_error_ratio, from.max_error_ratio);
  for (const auto& [name, n] : from.counts) into.counts[name] += n;
  for (const auto& [name, m] : from.maxima) into.maxima[name] = std::max(into.maxima[name], m);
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

}  // namespace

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

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::kMatch: return "match";
    case Verdict::kBoundary: return "boundary";
    case Verdict::kMismatch: return "mismatch";
  }
  return "?";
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

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    s.index = std::stoull(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("junk");
    const std::string rest = text.substr(slash + 1);
    s.count = std::stoull(rest, &used);
    if (used != rest.size()) throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    throw InputError("out_of_range", "--shard", "expected I/N with integers, got \"" + text + "\"");
  }
  if (s.count == 0 || s.index >= s.count) {
    throw InputError("out_of_range", "--shard", "expected 0 <= I < N, got \"" + text + "\"");
  }
  return s;
}

bool CampaignSummary::any_mismatch() const {
  return std::any_of(results.begin(), results.end(), [](const CoreSummary& r) { return r.mismatch > 0; });
}

Json CampaignSummary::to_json() const {
  Json shard_list = Json::array();
  for (const Shard& s : shards) shard_list.push_back(std::to_string(s.index) + "/" + std::to_string(s.count));
  Json out{{"cases", cases}, {"seed", seed}, {"shards", shard_list}, {"results", Json::array()}};
  for (const CoreSummary& r : results) {
    Json j{{"core", r.core},         {"scalar", r.scalar},
           {"match", r.match},       {"boundary", r.boundary},
           {"mismatch", r.mismatch}, {"max_error_ulps", r.max_error_ulps},
           {"max_error_over_tolerance", r.max_error_ratio},
           {"worst_input", r.worst_input}};
    if (r.worst_index != UINT64_MAX) j["worst_case"] = r.worst_index;
    if (r.mismatch > 0) j["first_mismatch"] = r.first_mismatch;
    if (r.first_mismatch_index != UINT64_MAX) j["first_mismatch_case"] = r.first_mismatch_index;
    j["cases_run"] = r.cases_run;
    if (r.samples_per_case != 1) j["samples_per_case"] = r.samples_per_case;
    if (!r.counts.empty()) j["counts"] = r.counts;
    if (!r.maxima.empty()) j["maxima"] = r.maxima;
    out["results"].push_back(std::move(j));
  }
  return out;
}

CampaignSummary CampaignSummary::from_json(const Json& j, const std::string& field) {
  CampaignSummary s;
  try {
    s.cases = j.at("cases").get<std::uint64_t>();
    s.seed = j.at("seed").get<std::uint64_t>();
    for (const Json& sh : j.at("shards")) s.shards.push_back(parse_shard(sh.get<std::string>()));
    for (const Json& r : j.at("results")) {
      CoreSummary c;
      c.core = r.at("core").get<std::string>();
      c.scalar = r.at("scalar").get<std::string>();
      c.match = r.at("match").get<std::uint64_t>();
      c.boundary = r.at("boundary").get<std::uint64_t>();
      c.mismatch = r.at("mismatch").get<std::uint64_t>();
      const Json& e = r.at("max_error_ulps");
      c.max_error_ulps = e.is_string() ? std::stod(e.get<std::string>()) : e.get<double>();
      c.max_error_ratio = r.value("max_error_over_tolerance", 0.0);
      c.worst_input = r.value("worst_input", Json(nullptr));
      c.worst_index = r.value("worst_case", UINT64_MAX);
      c.first_mismatch = r.value("first_mismatch", Json(nullptr));
      c.first_mismatch_index = r.value("first_mismatch_case", UINT64_MAX);
      c.cases_run = r.at("cases_run").get<std::uint64_t>();
      c.samples_per_case = r.value("samples_per_case", std::uint64_t{1});
      c.counts = r.value("counts", std::map<std::string, std::uint64_t>{});
      c.maxima = r.value("maxima", std::map<std::string, double>{});
      s.results.push_back(std::move(c));
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError("wrong_type", field, std::string("not a diff summary: ") + e.what());
  }
  return s;
}

CampaignSummary run_campaign(const std::vector<std::unique_ptr<CoreBinding>>& bindings,
                             const std::string& law, std::uint64_t cases, std::uint64_t seed,
                             Shard shard, unsigned threads,
                             const std::function<void(std::uint64_t, std::uint64_t)>& progress) {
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
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  CampaignSummary summary;
  summary.cases = cases;
  summary.seed = seed;
  summary.shards = {shard};
  // Case indices of this shard: shard.index, shard.index + count, ... below the binding's cases.
  auto mine_of = [&](const CoreBinding* b) {
    const std::uint64_t n = cases_for(cases, b->samples_per_case());
    return n > shard.index ? (n - shard.index + shard.count - 1) / shard.count : 0;
  };
  std::uint64_t total = 0;
  for (const CoreBinding* b : selected) total += mine_of(b);
  std::atomic<std::uint64_t> done{0};
  for (const CoreBinding* b : selected) {
    const std::uint64_t mine = mine_of(b);
    std::vector<CoreSummary> partial(threads);
    std::vector<std::thread> workers;
    std::mutex error_mutex;
    std::exception_ptr error;
    for (unsigned t = 0; t < threads; ++t) {
      workers.emplace_back([&, t] {
        try {
          for (std::uint64_t k = t; k < mine; k += threads) {
            const std::uint64_t index = shard.index + k * shard.count;
            absorb(partial[t], index, b->run_case(seed, index));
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
    for (const CoreSummary& p : partial) absorb_summary(s, p);
    s.cases_run = mine;
    s.samples_per_case = b->samples_per_case();
    summary.results.push_back(std::move(s));
  }
  if (progress) progress(total, total);
  return summary;
}

CampaignSummary merge_summaries(const std::vector<CampaignSummary>& parts) {
  if (parts.empty()) throw InputError("missing_field", "--merge", "nothing to merge");
  CampaignSummary merged;
  merged.cases = parts[0].cases;
  merged.seed = parts[0].seed;
  std::uint64_t count = parts[0].shards.empty() ? 1 : parts[0].shards[0].count;
  std::vector<bool> seen(count, false);
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const CampaignSummary& part = parts[p];
    const std::string field = "--merge[" + std::to_string(p) + "]";
    if (part.cases != merged.cases || part.seed != merged.seed) {
      throw InputError("incompatible_summaries", field, "cases/seed differ from the first summary");
    }
    for (const Shard& s : part.shards) {
      if (s.count != count) throw InputError("incompatible_summaries", field, "shard counts differ");
      if (seen[s.index]) {
        throw InputError("incompatible_summaries", field,
                         "shard " + std::to_string(s.index) + "/" + std::to_string(count) + " appears twice");
      }
      seen[s.index] = true;
      merged.shards.push_back(s);
    }
    for (const CoreSummary& r : part.results) {
      auto it = std::find_if(merged.results.begin(), merged.results.end(), [&](const CoreSummary& m) {
        return m.core == r.core && m.scalar == r.scalar;
      });
      if (it == merged.results.end()) {
        CoreSummary fresh;
        fresh.core = r.core;
        fresh.scalar = r.scalar;
        fresh.samples_per_case = r.samples_per_case;
        merged.results.push_back(fresh);
        it = merged.results.end() - 1;
      }
      absorb_summary(*it, r);
      it->cases_run += r.cases_run;
    }
  }
  std::sort(merged.shards.begin(), merged.shards.end(),
            [](const Shard& a, const Shard& b) { return a.index < b.index; });
  return merged;
}

}  // namespace imsmc::oracle
