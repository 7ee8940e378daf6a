// `imsmc evidence --out DIR [--seed S] [--cases N]`: the evidence bundle.
//
// DIR/designs/*.json      design records of every default configuration (50 digits)
// DIR/gains/*             deployment gains (JSON + C++ header) for float and double
// DIR/campaign/diff.json  differential campaign of every production core against the reference
// DIR/certificates/*.json exact-rational certificates of the deployed gains (float, double),
//                         each re-checked by the kernel from its own JSON before it is listed
// DIR/scenarios/NAME/*    every built-in scenario with the reference controller: trace.csv,
//                         summary.json, plots.gp and the PNG figures
// DIR/report.md, .html    designs, errata, certificates, campaign table, scenarios with their
//                         figures, traceability
// DIR/manifest.json       SHA-256 of every file, tool and library versions, seeds
// The bundle is built in a staging directory and renamed into place: a failed run leaves
// nothing. Same inputs give the same bytes, except manifest.json's "created" timestamp.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <sstream>

#include "imsmc/oracle/cli/commands.hpp"
#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/diff/diff.hpp"
#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/oracle/evidence/traceability.hpp"
#include "imsmc/oracle/io/contract.hpp"
#include "imsmc/oracle/io/sha256.hpp"
#include "imsmc/oracle/io/version_info.hpp"
#include "imsmc/oracle/prove/prove.hpp"
#include "imsmc/oracle/scenarios/scenario_outputs.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::oracle {
namespace fs = std::filesystem;
namespace {

struct DefaultConfig {
  const char* name;
  const char* spec;
  const char* note;
};

const DefaultConfig kDefaults[] = {
    {"paper1-continuous", kPaper1ContinuousSpec, "paper 1 continuous law as published (Q = 100 I, K = 45)"},
    {"paper1-continuous-certified", kPaper1ContinuousCertifiedSpec, "certified alternative Q = diag(1, 0.1), K = 45"},
    {"paper1-discrete", kPaper1DiscreteSpec, "paper 1 discrete law (Ts = 0.01 s, Kd = 0.012)"},
    {"paper2-block-control", kPaper2BlockControlSpec, "paper 2 Tables 1-2, full-state block control"},
};

// Paper equation -> reference -> production -> tests (the traceability table).
struct Trace {
  const char* equation;
  const char* reference;
  const char* production;
  const char* tests;
};
const Trace kTraceability[] = {
    {"[P1 (30)] CARE", "reference::care, design_continuous_sector", "(design only)", "tests/design/*"},
    {"[P1 (40)] gain condition, K0", "design_continuous_sector (K0, K_min, K_ok)", "(design only)",
     "tests/design/*, tests/proofs/obligations_test.cc"},
    {"[P1 (39)] continuous law + [P1 (38)] sigma", "reference::pr_sector_continuous_step",
     "production::PrSectorContinuous", "tests/laws/sector_*, tests/production/pr_sector_continuous_test.cc, campaign"},
    {"[P1 (41)] ZOH Phi, Gamma", "reference::zoh", "(design only)", "tests/design/*, tests/models/paper1_test.cc"},
    {"[P1 (47)] DARE, S_d", "reference::dare, design_discrete_sector", "PrSectorDiscreteGains", "tests/design/*, tests/oracle/deployment_test.cc"},
    {"[P1 (47)] discrete law", "reference::pr_sector_discrete_step", "production::PrSectorDiscrete",
     "tests/laws/sector_*, tests/production/pr_sector_discrete_test.cc, tests/oracle/check_test.cc, campaign"},
    {"[P1 (1)], [P1 (2)-(4)], [P1 (6)] dq model, FOC, position model", "reference/motor_paper1.hpp", "production/transforms.hpp",
     "tests/models/paper1_test.cc, tests/production/transforms_test.cc"},
    {"[P2 (1)] alpha-beta model", "reference::paper2_continuous_rhs / continuous_flow", "(plant)", "tests/models/*"},
    {"[P2 (3)], [P2 (4)] discrete model (derived torque factor)", "reference::paper2_discrete_step",
     "production::MotorDiscrete", "tests/models/paper2_test.cc, tests/production/motor_observer_test.cc"},
    {"[P2 (5)-(8)] to [P2 (12)], [P2 steps] block control", "reference::block_control_step", "production::BlockControl",
     "tests/laws/paper2_*, tests/production/block_control_test.cc"},
    {"[P2 (15)], [P2 (16)-(19)] flux/load observer, Jury", "reference/observers.hpp", "production::FluxLoadObserver",
     "tests/laws/paper2_*, tests/production/motor_observer_test.cc, tests/proofs/*"},
};

const char* kErrata[] = {
    "[P1 errata 1], [P1 errata 4], [P1 errata 9]: (5) lacks the torque term (Kt/J) iqs; (30) etc. print "
    "P A^T for P A; Gamma lacks B.",
    "[P1 errata 7], [P1 errata 8]: the continuous gain condition is K > max(SB/2, K0) with (40) a matrix "
    "inequality; the paper's K = 45 with Q = 100 I violates it (K_min = 913.7) - see the design record K_ok = false.",
    "[P1 errata 11], [P1 errata 12]: 0 <= Kd <= 1 does not guarantee one-step sector entry; alpha is unused by "
    "the printed discrete law.",
    "[P2 errata 1]: spurious M in the omega/theta updates of (4) and in c1; the derived c1 = (mu/alpha)(1-a) is "
    "used (tests/models/paper2_test.cc measures the discrepancy against the integrated current-fed model).",
    "[P2 errata 5], [P2 errata 6], [P2 errata 8], [P2 errata 9]: B1_bar order, missing squares in f1_bar, "
    "k_i > 0 must be 0 < k_i < 1, Jury region garbled.",
};

// Where this project's measurements disagree with the preliminary checks quoted in
// docs/equations.md, with the evidence.
const char* kSpecFindings[] = {
    "[P1 (47)]: the preliminary simulation counted 5 active samples for the discrete pi-step; the exact "
    "sampled model gives 3 on [0, 3 s] (k = 0, 101, 242), on the design model and on the dq plant alike; active "
    "samples recur about every 1.4 s, so 5 corresponds to a horizon of about 5.4 s (scenarios/paper1-discrete*, "
    "tests/scenarios).",
    "[P2 steps]: the preliminary closed-loop check saw no saturation in the full-state paper-2 loop; the "
    "reference saturates for 2 samples at start-up (||u_eq|| > u0 while the flux builds up from 0.001 Wb; "
    "scenarios/paper2-full-state).",
    "[P1 defaults]: the preliminary check reported about 13 switches for paper 1's continuous law; the sampled "
    "hysteresis law gives 6 sigma transitions (3 active intervals) with the same settling time (1.54 s) and "
    "max |u| (0.773 A); the count of 13 presumably uses another convention (e.g. sign changes of s).",
    "[P1 (30)]: an S-lemma certificate written M + tau (S^T S - Delta) <= 0 covers the wrong region; for the "
    "cone (S x)^2 <= x^T Delta x the valid certificate is M - tau (S^T S - Delta) <= 0, tau >= 0 (proofs/docs; "
    "the kernel checks this one).",
};

std::string fmt_double(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

// A table rendered as Markdown and HTML from the same cells.
struct Table {
  std::vector<std::string> head;
  std::vector<std::vector<std::string>> rows;
  std::string markdown() const {
    std::string md = "|";
    for (const auto& h : head) md += " " + h + " |";
    md += "\n|";
    for (std::size_t i = 0; i < head.size(); ++i) md += "---|";
    md += "\n";
    for (const auto& r : rows) {
      md += "|";
      for (const auto& c : r) md += " " + c + " |";
      md += "\n";
    }
    return md;
  }
  std::string html() const {
    std::string h = "<table>\n<tr>";
    for (const auto& c : head) h += "<th>" + html_escape(c) + "</th>";
    h += "</tr>\n";
    for (const auto& r : rows) {
      h += "<tr>";
      for (const auto& c : r) h += "<td>" + html_escape(c) + "</td>";
      h += "</tr>\n";
    }
    return h + "</table>\n";
  }
};

std::string field_or(const Json& j, const char* key) {
  if (!j.contains(key)) return "-";
  const Json& v = j[key];
  if (v.is_string()) {
    // Decimal strings at 50 digits: shown with 7 significant digits (the record has them all).
    if (const auto q = reference::parse_exact(v.get<std::string>())) {
      return reference::to_decimal(reference::from_rational<double>(*q), 7);
    }
    return v.get<std::string>();
  }
  return v.dump();
}

}  // namespace

namespace {
// One line per stage on stderr, so a long run is never silent (stdout stays the JSON summary).
void progress(const std::string& stage) { std::cerr << "imsmc evidence: " << stage << std::endl; }
}  // namespace

int run_evidence(const EvidenceOptions& options) {
  reference::ScopedDigits digits(kDefaultDigits);
  StagedDirectory out(options.out_dir, options.force);  // refuses a bad --out before any work
  const TraceabilityReport traceability = traceability_report_for(options.junit_path);  // a bad --junit: exit 2
  const fs::path root = out.staging();
  fs::create_directories(root / "designs");
  fs::create_directories(root / "gains");
  fs::create_directories(root / "campaign");
  std::vector<std::string> files{kOutputMarker};  // the marker StagedDirectory writes is part of the bundle
  auto put = [&](const std::string& rel, const std::string& text) {
    write_file_atomic(root / rel, text);
    files.push_back(rel);
  };

  Table designs{{"configuration", "law", "key results", "residual"}, {}};
  progress("design records and deployment gains of " + std::to_string(std::size(kDefaults)) + " configurations");
  for (const DefaultConfig& c : kDefaults) {
    const Json spec = parse_json_exact(c.spec);
    const Json record = design_record(spec, "");
    put(std::string("designs/") + c.name + ".json", record.dump(2) + "\n");
    const std::string spec_hash = sha256_hex(c.spec);
    const auto records = deployment_records(spec, "");
    for (const char* scalar : {"float", "double"}) {
      put(std::string("gains/") + c.name + "." + scalar + ".json", gains_json(records, scalar, spec_hash).dump(2) + "\n");
      // One namespace per header (imsmc_generated::paper1_discrete_float, ...), so a firmware
      // build can include any of them together.
      std::string ns = std::string("imsmc_generated::") + c.name + "_" + scalar;
      std::replace(ns.begin(), ns.end(), '-', '_');
      put(std::string("gains/") + c.name + "." + scalar + ".hpp", gains_header(records, scalar, spec_hash, ns));
    }
    std::string key;
    if (record.contains("K_min")) {
      key = "K_min = " + field_or(record, "K_min") + ", K0 = " + field_or(record, "K0") + ", SB = " +
            field_or(record, "SB") + ", K_ok = " + field_or(record, "K_ok");
    } else if (record.contains("SGamma")) {
      key = "S_d Gamma = " + field_or(record, "SGamma");
    } else if (record.contains("observer")) {
      key = "jury_ok = " + record["observer"].value("jury_ok", Json()).dump() + ", c1 = " +
            field_or(record["constants"], "c1");
    }
    designs.rows.push_back({c.name, record.value("law", std::string("?")), key, field_or(record, "riccati_residual")});
  }

  // Certificates of what is deployed, re-checked by the kernel from the JSON alone.
  Table certificates{{"configuration", "scalar", "proved", "refuted", "unknown", "re-checked", "refuted obligations"}, {}};
  fs::create_directories(root / "certificates");
  bool all_rechecked = true;
  progress("exact certificates (" + std::to_string(2 * std::size(kDefaults)) + ", each re-checked by the kernel)");
  for (const DefaultConfig& c : kDefaults) {
    for (const char* scalar : {"float", "double"}) {
      const Json cert = prove_certificate(parse_json_exact(c.spec), sha256_hex(c.spec), scalar);
      const Json recheck = recheck_report(cert);
      all_rechecked = all_rechecked && recheck["rechecked"].get<bool>();
      put(std::string("certificates/") + c.name + "." + scalar + ".json", cert.dump(2) + "\n");
      std::size_t proved = 0, refuted = 0, unknown = 0;
      std::string refuted_ids;
      for (const Json& o : cert["obligations"]) {
        const std::string status = o["status"];
        if (status == "proved") ++proved;
        else if (status == "refuted") ++refuted, refuted_ids += (refuted_ids.empty() ? "" : ", ") + o["id"].get<std::string>();
        else ++unknown;
      }
      certificates.rows.push_back({c.name, scalar, std::to_string(proved), std::to_string(refuted),
                                   std::to_string(unknown), recheck["rechecked"].get<bool>() ? "yes" : "NO",
                                   refuted_ids.empty() ? "-" : refuted_ids});
    }
  }

  const std::uint64_t cases = options.cases == 0 ? 200000 : options.cases;
  progress("differential campaign, " + std::to_string(cases) + " cases per core, seed " + std::to_string(options.seed));
  const CampaignSummary campaign = run_campaign(make_bindings(), "all", cases, options.seed, Shard{0, 1}, 0, {});
  put("campaign/diff.json", campaign.to_json().dump(2) + "\n");
  Table table{{"core", "scalar", "match", "boundary", "mismatch", "max error [ulps]", "max error / tolerance"}, {}};
  for (const CoreSummary& r : campaign.results) {
    table.rows.push_back({r.core, r.scalar, std::to_string(r.match), std::to_string(r.boundary),
                          std::to_string(r.mismatch), fmt_double(r.max_error_ulps), fmt_double(r.max_error_ratio)});
  }
  // Every built-in scenario with the reference controller (names of docs/scenarios.md).
  Table scenarios{{"scenario", "impl", "metrics"}, {}};
  std::vector<std::pair<std::string, std::vector<std::string>>> figures;  // scenario -> PNGs
  progress("scenarios (" + std::to_string(builtin_scenario_names().size()) + ", reference controller)");
  for (const std::string& name : builtin_scenario_names()) {
    const fs::path dir = root / "scenarios" / name;
    fs::create_directories(dir);
    const ScenarioConfig config = builtin_scenario(name);
    const ScenarioOutputs written =
        write_scenario_outputs(dir, config, run_scenario(config, Impl::kReference, kDefaultDigits),
                               kDefaultDigits, std::nullopt);
    for (const std::string& f : written.files) files.push_back("scenarios/" + name + "/" + f);
    std::string metrics;
    const Json metric_values = written.summary.value("metrics", Json::object());  // named: items() refers to it
    for (const auto& [key, value] : metric_values.items()) {
      metrics += (metrics.empty() ? "" : ", ") + key + " = " + (value.is_number_float() ? fmt_double(value.get<double>()) : value.dump());
    }
    if (written.summary.contains("warning")) metrics += ". WARNING: " + written.summary["warning"].get<std::string>();
    if (!written.plots.written) metrics += ". Plots skipped: " + written.plots.reason;
    scenarios.rows.push_back({name, "reference", metrics});
    std::vector<std::string> pngs;
    for (const std::string& f : written.plots.files) pngs.push_back("scenarios/" + name + "/" + f);
    figures.emplace_back(name, pngs);
  }

  for (const auto& [rel, text] : traceability.files) {
    fs::create_directories((root / rel).parent_path());
    put(rel, text);
  }
  Table trace{{"paper equation", "reference", "production", "tests"}, {}};
  for (const Trace& t : kTraceability) trace.rows.push_back({t.equation, t.reference, t.production, t.tests});

  std::ostringstream md, html;
  md << "# imsmc evidence bundle\n\nTool: imsmc " << tool_version() << ". Campaign seed " << options.seed << ", "
     << cases << " cases per core. Reference at " << kDefaultDigits
     << " digits (designs) and float128 (campaign).\n\n## Designs of the default configurations\n\n"
     << designs.markdown() << "\nFull records: `designs/`. Deployment gains (rounded once from the reference): `gains/`.\n\n"
     << "## Errata of the papers (docs/equations.md [P1 errata], [P2 errata])\n\n";
  for (const char* e : kErrata) md << "- " << e << "\n";
  md << "\n## Findings against the preliminary checks of docs/equations.md (measured by this tool)\n\n";
  for (const char* f : kSpecFindings) md << "- " << f << "\n";
  md << "\n## Certificates of the deployed gains (exact rational arithmetic)\n\n" << certificates.markdown()
     << "\nEach certificate (`certificates/`) carries its exact inputs and was re-checked by the kernel from "
        "the JSON alone (`imsmc prove --recheck FILE`). Paper 1's own continuous configuration is refuted on "
        "the gain hypothesis ([P1 (40)]); the obligations and their derivations: `proofs/docs/`.\n";
  md << "\n## Differential campaign (production against reference)\n\n" << table.markdown()
     << "\nEvery sample is `match`, `boundary` (a decision margin inside its rounding sensitivity: either "
        "branch accepted) or `mismatch`. Tolerances are derived from each core's error budget; see "
        "`campaign/diff.json` for the worst samples with their inputs as hex floats.\n\n"
     << "## Scenarios (reference controller)\n\n" << scenarios.markdown() << "\n";
  for (const auto& [name, pngs] : figures) {
    if (pngs.empty()) continue;
    md << "### " << name << "\n\n";
    for (const std::string& png : pngs) md << "![" << png << "](" << png << ")\n";
    md << "\n";
  }
  md << "## Traceability\n\n" << trace.markdown() << traceability.markdown;
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>imsmc evidence</title></head><body>\n"
       << "<h1>imsmc evidence bundle</h1>\n<p>Tool: imsmc " << tool_version() << ". Campaign seed " << options.seed
       << ", " << cases << " cases per core.</p>\n<h2>Designs</h2>\n" << designs.html() << "<h2>Errata</h2>\n<ul>\n";
  for (const char* e : kErrata) html << "<li>" << html_escape(e) << "</li>\n";
  html << "</ul>\n<h2>Findings against the preliminary checks of docs/equations.md</h2>\n<ul>\n";
  for (const char* f : kSpecFindings) html << "<li>" << html_escape(f) << "</li>\n";
  html << "</ul>\n<h2>Certificates</h2>\n" << certificates.html() << "<h2>Differential campaign</h2>\n"
       << table.html() << "<h2>Scenarios (reference controller)</h2>\n" << scenarios.html();
  for (const auto& [name, pngs] : figures) {
    if (pngs.empty()) continue;
    html << "<h3>" << html_escape(name) << "</h3>\n<p>";
    for (const std::string& png : pngs) html << "<img src=\"" << png << "\" alt=\"" << png << "\" width=\"480\">\n";
    html << "</p>\n";
  }
  html << "<h2>Traceability</h2>\n" << trace.html() << traceability.html << "</body></html>\n";
  progress("report and manifest");
  put("report.md", md.str());
  put("report.html", html.str());

  Json manifest{{"tool", "imsmc " + tool_version()}, {"versions", version_info()},
                {"seeds", {{"campaign", options.seed}}}, {"cases_per_core", cases}, {"files", Json::array()}};
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  manifest["created"] = stamp;  // the only field that differs between identical runs
  for (const std::string& f : files) {
    manifest["files"].push_back({{"path", f}, {"sha256", sha256_file((root / f).string())},
                                 {"bytes", fs::file_size(root / f)}});
  }
  write_file_atomic(root / "manifest.json", manifest.dump(2) + "\n");
  out.commit();
  std::cout << Json{{"out", options.out_dir}, {"files", files.size() + 1}, {"mismatches", campaign.any_mismatch()},
                    {"certificates_rechecked", all_rechecked}}.dump()
            << std::endl;
  const std::string verdict = !all_rechecked          ? "a certificate did not re-check (a defect of the tool)"
                              : campaign.any_mismatch() ? "the campaign found mismatches (exit 1)"
                                                        : "no mismatch; every certificate re-checked";
  progress("bundle written to " + options.out_dir + " (" + std::to_string(files.size() + 1) + " files); read " +
           options.out_dir + "/report.html; " + verdict + "; check it later with imsmc evidence --verify " +
           options.out_dir);
  // A certificate the kernel does not re-check is a defect of the tool, not of the design.
  if (!all_rechecked) return kExitInternal;
  return campaign.any_mismatch() ? kExitViolation : kExitOk;
}

}  // namespace imsmc::oracle
