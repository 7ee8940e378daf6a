// Campaign summaries as JSON, read back with every member checked, and merged only when the
// shards belong to one campaign and cover it exactly once (or, asked for, partly).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <set>

#include "imsmc/oracle/diff/diff.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/io/text.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {
namespace {

// JSON has no infinity: a non-finite double (an output that overflowed) is written as a string
// rather than as nlohmann's lossy null, and read back by read_double.
Json number_json(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}

// A --rigorous campaign's binding that --rigorous does not enclose (the closed loops).
constexpr const char* kNotEnclosed = "not_enclosed";

std::string shard_text(const Shard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

std::string describe(const Json& j) {
  const std::string text = j.dump();
  return std::string(j.type_name()) + " " + (text.size() > 40 ? text.substr(0, 40) + "..." : text);
}

// Reads the members of one summary; every message names the source and the member.
class SummaryReader {
 public:
  explicit SummaryReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& code, const std::string& path, const std::string& what) const {
    throw InputError(code, source_, (path.empty() ? "" : path + ": ") + what);
  }

  void only_keys(const Json& obj, const std::string& path, std::initializer_list<const char*> known) const {
    if (!obj.is_object()) fail("wrong_type", path, "expected an object, got " + describe(obj));
    for (const auto& item : obj.items()) {
      if (std::none_of(known.begin(), known.end(), [&](const char* k) { return item.key() == k; })) {
        fail("unknown_field", join(path, item.key()), "not a member of a diff summary");
      }
    }
  }
  const Json* find(const Json& obj, const std::string& key) const {
    const auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }
  const Json& at(const Json& obj, const std::string& path, const std::string& key) const {
    const Json* m = find(obj, key);
    if (m == nullptr) fail("missing_field", join(path, key), "missing");
    return *m;
  }

  // An unsigned integer: a JSON integer >= 0, or a string of decimal digits (exact parser).
  std::uint64_t read_unsigned(const Json& j, const std::string& path) const {
    if (j.is_number_unsigned()) return j.get<std::uint64_t>();
    if (j.is_number_integer() && j.get<std::int64_t>() >= 0) return static_cast<std::uint64_t>(j.get<std::int64_t>());
    if (j.is_string()) {
      const std::string& t = j.get_ref<const std::string&>();
      std::uint64_t v = 0;
      const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
      if (!t.empty() && ec == std::errc() && end == t.data() + t.size()) return v;
    }
    fail("wrong_type", path, "expected an unsigned integer, got " + describe(j));
  }
  // A double: a JSON number, or a string holding one ("1.5e-3", "inf"; the exact parser's form).
  double read_double(const Json& j, const std::string& path) const {
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) {
      const std::string& t = j.get_ref<const std::string&>();
      double v = 0;
      const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
      if (!t.empty() && ec == std::errc() && end == t.data() + t.size()) return v;
    }
    fail("wrong_type", path, "expected a number, got " + describe(j));
  }
  std::string read_string(const Json& j, const std::string& path) const {
    if (!j.is_string()) fail("wrong_type", path, "expected a string, got " + describe(j));
    return j.get<std::string>();
  }
  const Json& read_array(const Json& j, const std::string& path) const {
    if (!j.is_array()) fail("wrong_type", path, "expected an array, got " + describe(j));
    return j;
  }
  Shard read_shard(const Json& j, const std::string& path) const {
    try {
      return parse_shard(read_string(j, path));
    } catch (const InputError& e) {
      fail("wrong_type", path, e.message());
    }
  }

  CoreSummary read_result(const Json& r, const std::string& path) const;
  RigorousSummary read_rigorous(const Json& r, const std::string& path) const;
  static std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

 private:
  std::string source_;
};

RigorousSummary SummaryReader::read_rigorous(const Json& r, const std::string& path) const {
  only_keys(r, path,
            {"proved_match", "undecided", "proved_mismatch", "undecided_at_boundary", "measured", "budget_exceeded",
             "max_budget_ratio", "worst_case", "worst_output", "first_proved_mismatch_case"});
  auto count = [&](const char* key) { return read_unsigned(at(r, path, key), join(path, key)); };
  RigorousSummary s;
  s.proofs.proved_match = count("proved_match");
  s.proofs.undecided = count("undecided");
  s.proofs.proved_mismatch = count("proved_mismatch");
  s.undecided_at_boundary = count("undecided_at_boundary");
  s.measured = count("measured");
  s.exceeded = count("budget_exceeded");
  s.max_budget_ratio = read_double(at(r, path, "max_budget_ratio"), join(path, "max_budget_ratio"));
  if (const Json* m = find(r, "worst_case")) {
    s.worst_index = read_unsigned(*m, join(path, "worst_case"));
    s.worst_output = read_string(at(r, path, "worst_output"), join(path, "worst_output"));
  }
  if (const Json* m = find(r, "first_proved_mismatch_case")) {
    s.first_proved_mismatch_index = read_unsigned(*m, join(path, "first_proved_mismatch_case"));
  }
  if ((s.proofs.proved_mismatch > 0) != (s.first_proved_mismatch_index != UINT64_MAX)) {
    fail("inconsistent_summary", join(path, "first_proved_mismatch_case"), "present exactly when proved_mismatch > 0");
  }
  if (s.undecided_at_boundary > s.proofs.undecided || s.exceeded > s.measured) {
    fail("inconsistent_summary", path, "undecided_at_boundary > undecided or budget_exceeded > measured");
  }
  return s;
}

CoreSummary SummaryReader::read_result(const Json& r, const std::string& path) const {
  only_keys(r, path,
            {"core", "scalar", "match", "boundary", "mismatch", "max_error_ulps", "max_error_over_tolerance",
             "worst_input", "worst_case", "first_mismatch", "first_mismatch_case", "cases_run", "samples_per_case",
             "counts", "maxima", "rigorous"});
  auto member = [&](const char* key) -> const Json& { return at(r, path, key); };
  CoreSummary c;
  c.core = read_string(member("core"), join(path, "core"));
  c.scalar = read_string(member("scalar"), join(path, "scalar"));
  c.match = read_unsigned(member("match"), join(path, "match"));
  c.boundary = read_unsigned(member("boundary"), join(path, "boundary"));
  c.mismatch = read_unsigned(member("mismatch"), join(path, "mismatch"));
  c.max_error_ulps = read_double(member("max_error_ulps"), join(path, "max_error_ulps"));
  c.max_error_ratio = read_double(member("max_error_over_tolerance"), join(path, "max_error_over_tolerance"));
  c.worst_input = member("worst_input");
  c.cases_run = read_unsigned(member("cases_run"), join(path, "cases_run"));
  if (const Json* m = find(r, "worst_case")) c.worst_index = read_unsigned(*m, join(path, "worst_case"));
  if (const Json* m = find(r, "first_mismatch")) c.first_mismatch = *m;
  if (const Json* m = find(r, "first_mismatch_case")) {
    c.first_mismatch_index = read_unsigned(*m, join(path, "first_mismatch_case"));
  }
  if (const Json* m = find(r, "samples_per_case")) c.samples_per_case = read_unsigned(*m, join(path, "samples_per_case"));
  if (const Json* m = find(r, "counts")) {
    if (!m->is_object()) fail("wrong_type", join(path, "counts"), "expected an object, got " + describe(*m));
    for (const auto& item : m->items()) c.counts[item.key()] = read_unsigned(item.value(), join(path, "counts." + item.key()));
  }
  if (const Json* m = find(r, "maxima")) {
    if (!m->is_object()) fail("wrong_type", join(path, "maxima"), "expected an object, got " + describe(*m));
    for (const auto& item : m->items()) c.maxima[item.key()] = read_double(item.value(), join(path, "maxima." + item.key()));
  }
  if (const Json* m = find(r, "rigorous"); m != nullptr && !(m->is_string() && *m == kNotEnclosed)) {
    c.rigorous = read_rigorous(*m, join(path, "rigorous"));
    const rigorous::ProofTally& t = c.rigorous->proofs;
    if (t.proved_match + t.undecided + t.proved_mismatch != c.cases_run) {
      fail("inconsistent_summary", join(path, "rigorous"), "its proofs do not add up to cases_run");
    }
  }
  if (c.samples_per_case == 0) fail("out_of_range", join(path, "samples_per_case"), "must be at least 1");
  // Each case has exactly one verdict: a summary whose counts disagree was altered or truncated.
  if (c.match + c.boundary + c.mismatch != c.cases_run) {
    fail("inconsistent_summary", path, "match + boundary + mismatch = " + std::to_string(c.match + c.boundary + c.mismatch) +
                                           " differs from cases_run = " + std::to_string(c.cases_run));
  }
  if ((c.mismatch > 0) != (c.first_mismatch_index != UINT64_MAX)) {
    fail("inconsistent_summary", join(path, "first_mismatch_case"), "present exactly when mismatch > 0");
  }
  return c;
}

}  // namespace

// The budget campaign's table: per enclosed binding, the largest production error (against the
// enclosure) over its tolerance; the campaign holds when no output exceeded its tolerance.
static Json budget_table(const CampaignSummary& s) {
  Json table = Json::array();
  for (const CoreSummary& r : s.results) {
    if (!r.rigorous) continue;
    Json row{{"core", r.core},
             {"scalar", r.scalar},
             {"max_budget_ratio", number_json(r.rigorous->max_budget_ratio)},
             {"measured", r.rigorous->measured},
             {"budget_exceeded", r.rigorous->exceeded}};
    if (r.rigorous->worst_index != UINT64_MAX) row["worst_case"] = r.rigorous->worst_index, row["worst_output"] = r.rigorous->worst_output;
    table.push_back(std::move(row));
  }
  return Json{{"holds", !s.any_budget_exceeded()}, {"per_core", std::move(table)}};
}

Json RigorousSummary::to_json() const {
  Json j = proofs.to_json();
  j["undecided_at_boundary"] = undecided_at_boundary;
  j["measured"] = measured;
  j["budget_exceeded"] = exceeded;
  j["max_budget_ratio"] = number_json(max_budget_ratio);
  if (worst_index != UINT64_MAX) j["worst_case"] = worst_index, j["worst_output"] = worst_output;
  if (first_proved_mismatch_index != UINT64_MAX) j["first_proved_mismatch_case"] = first_proved_mismatch_index;
  return j;
}

bool CampaignSummary::any_mismatch() const {
  return std::any_of(results.begin(), results.end(), [](const CoreSummary& r) {
    return r.mismatch > 0 || (r.rigorous && r.rigorous->proofs.proved_mismatch > 0);
  });
}

bool CampaignSummary::any_budget_exceeded() const {
  return std::any_of(results.begin(), results.end(), [](const CoreSummary& r) { return r.rigorous && r.rigorous->exceeded > 0; });
}

Json CampaignSummary::to_json() const {
  Json shard_list = Json::array();
  for (const Shard& s : shards) shard_list.push_back(shard_text(s));
  Json out{{"format", kSummaryFormat}, {"tool_version", tool_version}, {"law", law},       {"cases", cases},
           {"seed", seed},             {"shards", shard_list},          {"results", Json::array()}};
  if (partial()) {
    out["partial"] = true;
    out["missing_shards"] = missing_shards;
  }
  for (const CoreSummary& r : results) {
    Json j{{"core", r.core},         {"scalar", r.scalar},
           {"match", r.match},       {"boundary", r.boundary},
           {"mismatch", r.mismatch}, {"max_error_ulps", number_json(r.max_error_ulps)},
           {"max_error_over_tolerance", number_json(r.max_error_ratio)},
           {"worst_input", r.worst_input}};
    if (r.worst_index != UINT64_MAX) j["worst_case"] = r.worst_index;
    if (r.mismatch > 0) j["first_mismatch"] = r.first_mismatch;
    if (r.first_mismatch_index != UINT64_MAX) j["first_mismatch_case"] = r.first_mismatch_index;
    j["cases_run"] = r.cases_run;
    if (r.samples_per_case != 1) j["samples_per_case"] = r.samples_per_case;
    if (!r.counts.empty()) j["counts"] = r.counts;
    if (!r.maxima.empty()) {
      Json maxima = Json::object();
      for (const auto& [name, m] : r.maxima) maxima[name] = number_json(m);
      j["maxima"] = std::move(maxima);
    }
    if (rigorous) j["rigorous"] = r.rigorous ? r.rigorous->to_json() : Json(kNotEnclosed);
    out["results"].push_back(std::move(j));
  }
  if (rigorous) out["rigorous"] = true;
  if (budgets) out["budgets"] = budget_table(*this);
  return out;
}

CampaignSummary CampaignSummary::from_json(const Json& j, const std::string& source) {
  const SummaryReader in(source);
  if (!j.is_object() || j.find("format") == j.end() || j["format"] != kSummaryFormat) {
    in.fail("not_a_summary", "", std::string("not an imsmc diff summary (no \"format\": \"") + kSummaryFormat + "\")");
  }
  in.only_keys(j, "", {"format", "tool_version", "law", "cases", "seed", "shards", "partial", "missing_shards", "results",
                       "rigorous", "budgets"});
  CampaignSummary s;
  s.tool_version = in.read_string(in.at(j, "", "tool_version"), "tool_version");
  s.law = in.read_string(in.at(j, "", "law"), "law");
  s.cases = in.read_unsigned(in.at(j, "", "cases"), "cases");
  s.seed = in.read_unsigned(in.at(j, "", "seed"), "seed");
  const Json& shards = in.read_array(in.at(j, "", "shards"), "shards");
  if (shards.empty()) in.fail("out_of_range", "shards", "lists no shard");
  for (std::size_t i = 0; i < shards.size(); ++i) {
    s.shards.push_back(in.read_shard(shards[i], "shards[" + std::to_string(i) + "]"));
    if (s.shards.back().count != s.shards.front().count) {
      in.fail("inconsistent_summary", "shards[" + std::to_string(i) + "]", "shard count differs from shards[0]");
    }
  }
  if (const Json* m = in.find(j, "missing_shards")) {
    const Json& list = in.read_array(*m, "missing_shards");
    for (std::size_t i = 0; i < list.size(); ++i) {
      s.missing_shards.push_back(in.read_unsigned(list[i], "missing_shards[" + std::to_string(i) + "]"));
    }
  }
  if (const Json* m = in.find(j, "partial"); m != nullptr && (!m->is_boolean() || m->get<bool>() != s.partial())) {
    in.fail("inconsistent_summary", "partial", "must be true exactly when missing_shards is not empty");
  }
  if (const Json* m = in.find(j, "rigorous")) {
    if (!m->is_boolean() || !m->get<bool>()) in.fail("wrong_type", "rigorous", "expected true (absent for a plain campaign)");
    s.rigorous = true;
  }
  s.budgets = in.find(j, "budgets") != nullptr;  // a table derived from the results: rebuilt, not read
  if (s.budgets && !s.rigorous) in.fail("inconsistent_summary", "budgets", "a budget campaign is a rigorous one");
  const Json& results = in.read_array(in.at(j, "", "results"), "results");
  for (std::size_t i = 0; i < results.size(); ++i) {
    CoreSummary c = in.read_result(results[i], "results[" + std::to_string(i) + "]");
    // The shards' case indices below this binding's case count: what cases_run must be.
    std::uint64_t expected = 0;
    for (const Shard& sh : s.shards) expected += shard_size(cases_for(s.cases, c.samples_per_case), sh);
    if (c.cases_run != expected) {
      in.fail("inconsistent_summary", "results[" + std::to_string(i) + "].cases_run",
              std::to_string(c.cases_run) + ", but its shards of a " + std::to_string(s.cases) +
                  "-case campaign hold " + std::to_string(expected) + " cases");
    }
    if ((in.find(results[i], "rigorous") != nullptr) != s.rigorous) {
      in.fail("inconsistent_summary", "results[" + std::to_string(i) + "].rigorous",
              s.rigorous ? "required (an object or \"not_enclosed\") in a rigorous summary" : "only in a rigorous summary");
    }
    s.results.push_back(std::move(c));
  }
  return s;
}

Json read_summary_file(const std::string& path) {
  // Bounded like every JSON input; not parse_json_exact, since the merged summary re-emits the
  // members it does not judge (worst_input, first_mismatch) as the shards wrote them.
  return parse_summary_text(read_input_file(path, kMaxJsonTextBytes), path);
}

Json parse_summary_text(const std::string& text, const std::string& path) {
  if (const auto bad = first_invalid_utf8(text)) {
    throw InputError("invalid_utf8", path,
                     "invalid UTF-8 byte 0x" + hex_byte(static_cast<unsigned char>(text[*bad])) + " at byte " +
                         std::to_string(*bad) + " (JSON text must be UTF-8)");
  }
  // One key set per open object: a repeated key is an error, not a silently dropped value.
  std::vector<std::set<std::string>> open_objects;
  auto reject_duplicates = [&](int, Json::parse_event_t event, Json& parsed) {
    if (event == Json::parse_event_t::object_start) open_objects.emplace_back();
    if (event == Json::parse_event_t::object_end) open_objects.pop_back();
    if (event == Json::parse_event_t::key && !open_objects.back().insert(parsed.get<std::string>()).second) {
      throw InputError("duplicate_key", path, "key \"" + sanitize_text(parsed.get<std::string>(), 200) +
                                                  "\" appears twice in one object");
    }
    return true;
  };
  try {
    return Json::parse(text, reject_duplicates);
  } catch (const Json::parse_error& e) {
    throw InputError("invalid_json", path, "malformed JSON at byte " + std::to_string(e.byte));
  } catch (const Json::out_of_range&) {
    // nlohmann reads JSON numbers as double: a literal such as 1e999999 overflows it.
    throw InputError("out_of_range", path, "a number is outside the range of a double (finite, at most about 1.8e308)");
  }
}

CampaignSummary merge_summaries(const std::vector<CampaignSummary>& parts, const std::vector<std::string>& names,
                                bool allow_partial) {
  if (parts.empty()) throw InputError("missing_field", "--merge", "nothing to merge");
  auto name_of = [&](std::size_t p) { return p < names.size() ? names[p] : "--merge[" + std::to_string(p) + "]"; };
  const CampaignSummary& first = parts[0];
  CampaignSummary merged;
  merged.tool_version = first.tool_version;
  merged.law = first.law;
  merged.cases = first.cases;
  merged.seed = first.seed;
  merged.rigorous = first.rigorous;
  merged.budgets = first.budgets;
  for (const CoreSummary& r : first.results) {
    CoreSummary fresh;
    if (r.rigorous) fresh.rigorous.emplace();
    fresh.core = r.core;
    fresh.scalar = r.scalar;
    fresh.samples_per_case = r.samples_per_case;
    merged.results.push_back(std::move(fresh));
  }
  const std::uint64_t count = first.shards.at(0).count;
  std::map<std::uint64_t, std::size_t> owner;  // shard index -> the part that holds it
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const CampaignSummary& part = parts[p];
    auto differs = [&](const std::string& what, const std::string& mine, const std::string& theirs) {
      if (mine != theirs) {
        throw InputError("incompatible_summaries", name_of(p),
                         what + " " + mine + " differs from " + theirs + " in " + name_of(0) + ": not a shard of the same campaign");
      }
    };
    differs("tool_version", part.tool_version, first.tool_version);
    differs("law", part.law, first.law);
    differs("cases", std::to_string(part.cases), std::to_string(first.cases));
    differs("seed", std::to_string(part.seed), std::to_string(first.seed));
    auto kind = [](const CampaignSummary& c) {
      return std::string(c.budgets ? "a budget campaign (--rigorous --budgets)" : c.rigorous ? "a --rigorous campaign" : "a plain campaign");
    };
    if (kind(part) != kind(first)) {
      throw InputError("incompatible_summaries", name_of(p),
                       "is " + kind(part) + " and " + name_of(0) + " is " + kind(first) + ": shards of one campaign only");
    }
    differs("shard count", std::to_string(part.shards.at(0).count), std::to_string(count));
    if (part.results.size() != merged.results.size() ||
        !std::equal(part.results.begin(), part.results.end(), merged.results.begin(), [](const CoreSummary& a, const CoreSummary& b) {
          return a.core == b.core && a.scalar == b.scalar && a.samples_per_case == b.samples_per_case;
        })) {
      throw InputError("incompatible_summaries", name_of(p), "its cores and scalars differ from those of " + name_of(0));
    }
    for (const Shard& s : part.shards) {
      const auto [it, fresh] = owner.emplace(s.index, p);
      if (!fresh) {
        throw InputError("duplicate_shard", name_of(p),
                         "shard " + shard_text(s) + " is also in " + name_of(it->second) + ": shards must be disjoint");
      }
      merged.shards.push_back(s);
    }
    for (std::size_t i = 0; i < part.results.size(); ++i) {
      absorb_summary(merged.results[i], part.results[i]);
      merged.results[i].cases_run += part.results[i].cases_run;
    }
  }
  std::sort(merged.shards.begin(), merged.shards.end(), [](const Shard& a, const Shard& b) { return a.index < b.index; });
  // The covered indices are sorted and distinct: walk the gaps instead of 0..count (count may be huge).
  std::uint64_t next = 0;
  for (const Shard& s : merged.shards) {
    for (; next < s.index; ++next) merged.missing_shards.push_back(next);
    next = s.index + 1;
  }
  for (; next < count; ++next) merged.missing_shards.push_back(next);
  if (merged.partial() && !allow_partial) {
    std::string list;
    for (std::size_t i = 0; i < merged.missing_shards.size() && i < 20; ++i) {
      list += (i == 0 ? "" : ", ") + std::to_string(merged.missing_shards[i]);
    }
    if (merged.missing_shards.size() > 20) list += " and " + std::to_string(merged.missing_shards.size() - 20) + " more";
    throw InputError("incomplete_shards", "--merge",
                     "shards " + list + " of " + std::to_string(count) +
                         " are missing; give their files, or --allow-partial to merge the others");
  }
  return merged;
}

}  // namespace imsmc::oracle
