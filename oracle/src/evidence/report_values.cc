// The report's tables and prose values computed from the run (report_values.hpp).
#include "report_values.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "imsmc/oracle/deploy/core.hpp"
#include "imsmc/reference/numeric_io.hpp"

namespace imsmc::oracle::evidence {
namespace fs = std::filesystem;
namespace {

// Obligations the bundle must refute: paper 1's continuous law as published (Q = 100 I, K = 45)
// violates its gain condition [P1 (40)] ([P1 errata 8]), and with that gain the Lyapunov function
// does not decrease outside the inner sector (the kernel finds a counterexample x), in every
// deployed scalar.
struct ExpectedRefutation {
  const char* configuration;
  const char* obligation;
};
const ExpectedRefutation kExpectedRefutations[] = {{"paper1-continuous", "pr_continuous.gain_hypothesis"},
                                                   {"paper1-continuous", "pr_continuous.active_decrease"}};

bool expected_refutation(const std::string& configuration, const std::string& id) {
  return std::any_of(std::begin(kExpectedRefutations), std::end(kExpectedRefutations),
                     [&](const ExpectedRefutation& e) { return configuration == e.configuration && id == e.obligation; });
}

// An exact number of a certificate (decimal or p/q text) with 4 significant digits, the exact
// fraction too when it is short.
std::string exact_cell(const Json& v) {
  if (!v.is_string()) return v.is_number() ? fmt_double(v.get<double>()) : "-";
  const std::string text = v.get<std::string>();
  const auto slash = text.find('/');
  const auto num = reference::parse_exact(text.substr(0, slash));
  const auto den = slash == std::string::npos ? reference::parse_exact("1") : reference::parse_exact(text.substr(slash + 1));
  if (!num || !den) return text;
  const std::string approx =
      fmt_double(reference::from_rational<double>(*num) / reference::from_rational<double>(*den));
  return slash != std::string::npos && text.size() <= 12 ? text + " = " + approx : approx;
}

std::string witness_cell(const Json& obligation, const char* key) {
  if (obligation.contains("witness") && obligation["witness"].is_object() && obligation["witness"].contains(key)) {
    return exact_cell(obligation["witness"][key]);
  }
  return "-";
}

std::string share(std::uint64_t part, std::uint64_t whole) {
  if (whole == 0) return "-";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << 100.0 * static_cast<double>(part) / static_cast<double>(whole) << "%";
  return s.str();
}

std::string ratio(std::uint64_t part, std::uint64_t whole) {
  if (whole == 0) return "-";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(3);
  s << static_cast<double>(part) / static_cast<double>(whole);
  return s.str();
}

// The tolerance basis of every output and the decisions ("" as their rule) a sample's detail
// names, in order.
void collect_rules(const Json& j, std::vector<std::pair<std::string, std::string>>& rules) {
  const auto add = [&](const std::string& name, const std::string& rule) {
    if (std::find(rules.begin(), rules.end(), std::make_pair(name, rule)) == rules.end()) rules.emplace_back(name, rule);
  };
  if (j.is_object()) {
    if (j.contains("outputs") && j["outputs"].is_object()) {
      for (const auto& [name, check] : j["outputs"].items()) {
        if (check.is_object() && check.contains("tolerance_basis") && check["tolerance_basis"].is_string()) {
          add(name, check["tolerance_basis"].get<std::string>());
        }
      }
    }
    if (j.contains("decision") && j["decision"].is_string() && j.contains("sensitivity")) {
      add(j["decision"].get<std::string>(), "");  // a decision: no tolerance, a boundary rule
    }
    for (const auto& [key, member] : j.items()) {
      if (key != "outputs") collect_rules(member, rules);
    }
  } else if (j.is_array()) {
    for (const Json& e : j) collect_rules(e, rules);
  }
}

// How many of the first `cases` cases a core aims at a decision boundary, or -1 for a core that
// does not: the one-step PR-sector cores draw the cases i with i mod 3 = 2 on a sector edge
// (oracle/src/diff/diff_pr_sector.cc, generate_state), block_control aims those with
// (i / 2) mod 4 = 3 at ||u_eq|| = u0 (oracle/src/diff/diff_paper2.cc).
long long boundary_aimed(const std::string& name, std::uint64_t cases) {
  const std::optional<Core> core = core_from_name(name);  // nullopt for the closed-loop campaigns
  if (core == Core::kPrSectorDiscrete || core == Core::kPrSectorContinuous) return static_cast<long long>(cases / 3);
  if (core == Core::kBlockControl) return static_cast<long long>(2 * (cases / 8) + (cases % 8 > 6 ? cases % 8 - 6 : 0));
  return -1;
}

// The rules of a sample's detail, each with the outputs it applies to ("" for the decisions).
struct CoreRules {
  std::vector<std::pair<std::string, std::vector<std::string>>> rules;  ///< rule -> outputs
};

void merge_rules(CoreRules& into, const std::vector<std::pair<std::string, std::string>>& found) {
  for (const auto& [name, rule] : found) {
    auto it = std::find_if(into.rules.begin(), into.rules.end(), [&](const auto& r) { return r.first == rule; });
    if (it == into.rules.end()) it = into.rules.insert(into.rules.end(), {rule, {}});
    if (std::find(it->second.begin(), it->second.end(), name) == it->second.end()) it->second.push_back(name);
  }
}

// The values of the named columns of a trace.csv of the bundle.
std::vector<std::vector<double>> trace_columns(const fs::path& file, const std::vector<std::string>& names) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) throw std::logic_error("report: cannot read " + file.string());
  std::vector<std::string> head;
  for (std::stringstream cells(line); std::getline(cells, line, ',');) head.push_back(line);
  std::vector<std::size_t> at;
  for (const std::string& n : names) {
    const auto it = std::find(head.begin(), head.end(), n);
    if (it == head.end()) throw std::logic_error("report: " + file.string() + " has no column " + n);
    at.push_back(static_cast<std::size_t>(it - head.begin()));
  }
  std::vector<std::vector<double>> columns(names.size());
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    for (std::stringstream row(line); std::getline(row, line, ',');) cells.push_back(line);
    for (std::size_t c = 0; c < at.size(); ++c) {
      columns[c].push_back(at[c] < cells.size() ? std::strtod(cells[at[c]].c_str(), nullptr) : NAN);
    }
  }
  return columns;
}

std::string fmt_list(const std::vector<std::string>& items, const std::string& none) {
  if (items.empty()) return none;
  std::string s;
  for (const std::string& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

std::string fmt_count(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

void add_certificate(const std::string& configuration, const std::string& scalar, const Json& certificate,
                     bool rechecked, ReportContent& report, CertificateTally& tally) {
  std::size_t proved = 0, refuted = 0, unknown = 0;
  std::vector<std::string> refuted_ids;
  std::set<std::string> refuted_set;
  for (const Json& o : certificate.at("obligations")) {
    const std::string id = o.at("id").get<std::string>(), status = o.at("status").get<std::string>();
    if (status == "proved") {
      ++proved;
    } else if (status == "refuted") {
      ++refuted;
      refuted_ids.push_back(id);
      refuted_set.insert(id);
    } else {
      ++unknown;
    }
    report.obligations.rows.push_back({configuration, scalar, id, o.value("equation", std::string("-")), status,
                                       witness_cell(o, "eps"), witness_cell(o, "rho")});
    const std::string where = configuration + "." + scalar + ": " + id;
    if (status == "refuted") (expected_refutation(configuration, id) ? tally.expected_refuted : tally.unexpected_refuted).push_back(where);
  }
  for (const ExpectedRefutation& e : kExpectedRefutations) {
    if (configuration == e.configuration && refuted_set.count(e.obligation) == 0) {
      tally.expected_not_refuted.push_back(configuration + "." + scalar + ": " + e.obligation);
    }
  }
  report.certificates.rows.push_back({configuration, scalar, std::to_string(proved), std::to_string(refuted),
                                      std::to_string(unknown), rechecked ? "yes" : "NO", fmt_list(refuted_ids, "-")});
  ++tally.certificates;
  tally.obligations += proved + refuted + unknown;
  tally.proved += proved;
  tally.refuted += refuted;
  tally.unknown += unknown;
  tally.all_rechecked = tally.all_rechecked && rechecked;
}

void add_campaign(const CampaignSummary& campaign, ReportContent& report) {
  report.campaign = Table{{"core", "scalar", "cases", "samples per case", "match", "boundary", "boundary share",
                           "mismatch", "max error [ulps]", "max error / tolerance",
                           "tolerance rule |production - reference| <= ... (worst sample); boundary decisions"},
                          {}, "campaign", 2};
  report.boundary = Table{{"core", "scalar", "cases", "boundary", "boundary share", "cases aimed at a boundary",
                           "boundary / aimed"},
                          {}, "boundary", 2};
  for (const CoreSummary& r : campaign.results) {
    const std::string key = r.core + "." + r.scalar;
    const std::uint64_t cases = r.match + r.boundary + r.mismatch;
    std::vector<std::pair<std::string, std::string>> found;
    collect_rules(r.worst_input, found);
    CoreRules merged;
    merge_rules(merged, found);
    std::vector<std::string> rules, decisions;
    for (const auto& [rule, outputs] : merged.rules) {
      if (rule.empty()) decisions.push_back(fmt_list(outputs, "-"));
      else rules.push_back(fmt_list(outputs, "-") + ": " + rule);
    }
    std::string rule_cell;
    for (const std::string& rule : rules) rule_cell += (rule_cell.empty() ? "" : "; ") + rule;
    if (!decisions.empty()) rule_cell += (rule_cell.empty() ? "" : "; ") + std::string("boundary decisions: ") + fmt_list(decisions, "-");
    if (rule_cell.empty()) rule_cell = "-";
    report.campaign.rows.push_back({r.core, r.scalar, std::to_string(cases), std::to_string(r.samples_per_case),
                                    std::to_string(r.match), std::to_string(r.boundary), share(r.boundary, cases),
                                    std::to_string(r.mismatch), fmt_double(r.max_error_ulps),
                                    fmt_double(r.max_error_ratio), rule_cell});
    const long long aimed = boundary_aimed(r.core, cases);
    const std::string aimed_text = aimed < 0 ? "-" : std::to_string(aimed);
    const std::string aimed_ratio = aimed < 0 ? "-" : ratio(r.boundary, static_cast<std::uint64_t>(aimed));
    report.values["boundary." + key] = std::to_string(r.boundary);
    report.values["samples." + key] = std::to_string(cases);
    report.values["share." + key] = share(r.boundary, cases);
    report.values["aimed." + key] = aimed_text;
    report.values["aimed_ratio." + key] = aimed_ratio;
    if (r.boundary > 0 || aimed >= 0) {
      report.boundary.rows.push_back({r.core, r.scalar, std::to_string(cases), std::to_string(r.boundary),
                                      share(r.boundary, cases), aimed_text, aimed_ratio});
    }
  }
}

void add_scenario_values(ReportContent& report) {
  const fs::path scenarios = report.root / "scenarios";
  {  // paper 1 discrete: the samples with sigma = 1 [P1 (47)]
    const auto c = trace_columns(scenarios / "paper1-discrete" / "trace.csv", {"k", "t [s]", "sigma"});
    std::vector<std::string> ks;
    std::vector<double> ts;
    for (std::size_t i = 0; i < c[0].size(); ++i) {
      if (c[2][i] == 0.0) continue;
      ks.push_back(std::to_string(static_cast<long long>(c[0][i])));
      ts.push_back(c[1][i]);
    }
    const double gap = ts.size() >= 2 ? ts.back() - ts[ts.size() - 2] : NAN;
    report.values["p1d_active_k"] = fmt_list(ks, "none");
    report.values["p1d_last_gap_s"] = fmt_double(gap);
    report.values["p1d_fifth_active_t_s"] =
        ts.size() >= 2 && ts.size() < 5 ? fmt_double(ts.back() + gap * static_cast<double>(5 - ts.size())) : "-";
  }
  {  // paper 1 continuous: maximal runs of sigma = 1
    const auto c = trace_columns(scenarios / "paper1-continuous" / "trace.csv", {"sigma"});
    std::size_t intervals = 0;
    for (std::size_t i = 0; i < c[0].size(); ++i) intervals += c[0][i] != 0.0 && (i == 0 || c[0][i - 1] == 0.0);
    report.values["p1c_active_intervals"] = std::to_string(intervals);
  }
  {  // paper 2 full state: the saturated samples
    const auto c = trace_columns(scenarios / "paper2-full-state" / "trace.csv", {"t [s]", "saturated"});
    std::vector<std::string> ts;
    for (std::size_t i = 0; i < c[0].size(); ++i) {
      if (c[1][i] != 0.0) ts.push_back(fmt_double(c[0][i]));
    }
    report.values["p2fs_saturated_t"] = fmt_list(ts, "none");
  }
}

namespace {

Json bundle_json(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return nullptr;
  std::ostringstream text;
  text << in.rdbuf();
  return Json::parse(text.str());
}

const char* pass_fail(bool pass) { return pass ? "PASS" : "FAIL"; }

}  // namespace

bool add_verdict(const CertificateTally& tally, const CampaignSummary& campaign, const RunCounts& counts,
                 ReportContent& report) {
  Table& t = report.verdict = Table{{"check", "what ran", "result", "verdict"}, {}, "verdict", 1};
  t.rows.push_back({"designs", fmt_count(counts.designs, "default configuration", "default configurations"),
                    "designed; records in designs/, gains in gains/", "done"});
  const bool certificates_ok = tally.all_rechecked && tally.unexpected_refuted.empty() &&
                               tally.expected_not_refuted.empty() && tally.unknown == 0;
  t.rows.push_back({"certificates",
                    fmt_count(tally.certificates, "certificate", "certificates") + ", " +
                        fmt_count(tally.obligations, "obligation", "obligations"),
                    std::to_string(tally.proved) + " proved, " + std::to_string(tally.refuted) + " refuted (" +
                        std::to_string(tally.expected_refuted.size()) + " expected), " + std::to_string(tally.unknown) +
                        " unknown; " + (tally.all_rechecked ? "every one re-checked by the kernel" : "NOT all re-checked"),
                    pass_fail(certificates_ok)});
  std::uint64_t match = 0, boundary = 0, mismatch = 0;
  for (const CoreSummary& r : campaign.results) match += r.match, boundary += r.boundary, mismatch += r.mismatch;
  t.rows.push_back({"differential campaign",
                    fmt_count(campaign.results.size(), "core and scalar", "cores and scalars") + ", " +
                        std::to_string(campaign.cases) + " cases each, seed " + std::to_string(campaign.seed),
                    std::to_string(match) + " match, " + std::to_string(boundary) + " boundary, " +
                        std::to_string(mismatch) + " mismatch",
                    pass_fail(mismatch == 0)});
  t.rows.push_back({"scenarios", fmt_count(counts.scenarios, "scenario", "scenarios") + " (reference controller; production against the reference)",
                    fmt_count(counts.figures, "figure", "figures") + ", " +
                        fmt_count(counts.scenario_warnings, "warning", "warnings"),
                    "done"});
  bool requirements_ok = true;
  const Json trace = bundle_json(report.root / "traceability.json");
  if (trace.is_object() && trace.contains("counts")) {
    const Json& n = trace["counts"];
    const std::size_t pass = n.value("pass", 0), fail = n.value("fail", 0), not_run = n.value("not_run", 0);
    requirements_ok = fail == 0;
    t.rows.push_back({"requirements", fmt_count(pass + fail + not_run, "requirement", "requirements"),
                      std::to_string(pass) + " pass, " + std::to_string(fail) + " fail, " + std::to_string(not_run) +
                          " not run" + (trace["junit"].is_null() ? " (no --junit file)" : ""),
                      fail > 0 ? "FAIL" : trace["junit"].is_null() ? "not judged" : pass_fail(true)});
  }
  const Json coverage = bundle_json(report.root / "coverage.json");
  if (coverage.is_object() && coverage.contains("production")) {
    const Json& p = coverage["production"];
    t.rows.push_back({"structural coverage", "production cores (scripts/coverage)",
                      "statements " + p["line"].dump() + "%, branches " + p["branch"].dump() + "%, MC/DC " +
                          p["mcdc"].dump() + "%",
                      "reported"});
  }
  const Json pil = bundle_json(report.root / "pil-report.json");
  if (pil.is_object() && pil.contains("runs")) {
    t.rows.push_back({"target-in-the-loop", fmt_count(pil["runs"].size(), "run", "runs") + " (scripts/pil)",
                      std::to_string(counts.failed_target_runs) + " failed", pass_fail(counts.failed_target_runs == 0)});
  }
  const bool pass = certificates_ok && mismatch == 0 && requirements_ok && counts.failed_target_runs == 0;
  std::vector<std::string> reasons;
  if (mismatch > 0) reasons.push_back("the campaign found " + std::to_string(mismatch) + " mismatching cases");
  if (!tally.all_rechecked) reasons.push_back("a certificate did not re-check");
  if (!tally.unexpected_refuted.empty()) reasons.push_back("unexpected refutations: " + fmt_list(tally.unexpected_refuted, ""));
  if (!tally.expected_not_refuted.empty()) reasons.push_back("not refuted as expected: " + fmt_list(tally.expected_not_refuted, ""));
  if (tally.unknown > 0) reasons.push_back(std::to_string(tally.unknown) + " obligations neither proved nor refuted");
  if (!requirements_ok) reasons.push_back("a requirement's test failed");
  if (counts.failed_target_runs > 0) reasons.push_back("a target-in-the-loop run failed");
  report.values["verdict"] = pass_fail(pass);
  report.values["verdict_reason"] =
      pass ? "No mismatch, every certificate re-checked, and exactly the expected obligations refuted."
           : "Because " + fmt_list(reasons, "") + ".";
  report.values["expected_refutations"] = fmt_list(tally.expected_refuted, "nothing");
  return pass;
}

}  // namespace imsmc::oracle::evidence
