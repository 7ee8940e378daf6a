// The evidence bundle of `imsmc evidence --out DIR [--seed S] [--cases N]`:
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
// DIR/coverage.json       with --coverage C: C/coverage.json of scripts/coverage, unchanged (its
//                         table in the report)
// DIR/manifest.json       SHA-256 of every file, tool and library versions, seeds
// The bundle is built in a staging directory and renamed into place: a failed run leaves
// nothing. Same inputs give the same bytes, except manifest.json's "created" timestamp.
#include "imsmc/oracle/evidence/evidence_bundle.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <iterator>

#include "evidence_report.hpp"
#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/diff/diff.hpp"
#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/oracle/evidence/coverage_section.hpp"
#include "imsmc/oracle/evidence/pil_section.hpp"
#include "imsmc/oracle/evidence/traceability.hpp"
#include "imsmc/oracle/io/contract.hpp"
#include "imsmc/oracle/io/sha256.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/oracle/io/version_info.hpp"
#include "imsmc/oracle/prove/prove.hpp"
#include "imsmc/oracle/scenarios/scenario_outputs.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::oracle {
namespace fs = std::filesystem;
namespace {

using evidence::field_or;
using evidence::fmt_double;
using evidence::ReportContent;
using evidence::Table;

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

// One line per stage on stderr, so a long run is never silent (stdout stays the JSON summary).
void progress(const std::string& stage) { std::cerr << "imsmc evidence: " << stage << std::endl; }

/// The staging directory's files, in the order the manifest lists them.
struct BundleFiles {
  fs::path root;
  std::vector<std::string> files{kOutputMarker};  // the marker StagedDirectory writes is part of the bundle
  void put(const std::string& rel, const std::string& text) {
    write_file_atomic(root / rel, text);
    files.push_back(rel);
  }
};

/// designs/ and gains/: the design record of each default configuration and its deployment
/// gains (JSON and C++ header) in float and double.
Table write_designs(BundleFiles& b) {
  fs::create_directories(b.root / "designs");
  fs::create_directories(b.root / "gains");
  Table designs{{"configuration", "law", "key results", "residual"}, {}};
  progress("design records and deployment gains of " + std::to_string(std::size(kDefaults)) + " configurations");
  for (const DefaultConfig& c : kDefaults) {
    const Json spec = parse_json_exact(c.spec);
    const Json record = design_record(spec, "");
    b.put(std::string("designs/") + c.name + ".json", record.dump(2) + "\n");
    const std::string spec_hash = sha256_hex(c.spec);
    const Deployment deployment = deploy(spec, spec_hash);
    const std::vector<GainsRecord>& records = deployment.records;
    for (const char* scalar : {"float", "double"}) {
      b.put(std::string("gains/") + c.name + "." + scalar + ".json", gains_json(records, scalar, spec_hash).dump(2) + "\n");
      // One namespace per header (imsmc_generated::paper1_discrete_float, ...), so a firmware
      // build can include any of them together.
      std::string ns = std::string("imsmc_generated::") + c.name + "_" + scalar;
      std::replace(ns.begin(), ns.end(), '-', '_');
      b.put(std::string("gains/") + c.name + "." + scalar + ".hpp", gains_header(records, scalar, spec_hash, ns));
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
  return designs;
}

/// certificates/: the certificates of what is deployed, each re-checked by the kernel from the
/// JSON alone.
Table write_certificates(BundleFiles& b, bool& all_rechecked) {
  Table certificates{{"configuration", "scalar", "proved", "refuted", "unknown", "re-checked", "refuted obligations"}, {}};
  fs::create_directories(b.root / "certificates");
  progress("exact certificates (" + std::to_string(2 * std::size(kDefaults)) + ", each re-checked by the kernel)");
  for (const DefaultConfig& c : kDefaults) {
    for (const char* scalar : {"float", "double"}) {
      const Json cert = prove_certificate(parse_json_exact(c.spec), sha256_hex(c.spec), scalar);
      const Json recheck = recheck_report(cert);
      all_rechecked = all_rechecked && recheck["rechecked"].get<bool>();
      b.put(std::string("certificates/") + c.name + "." + scalar + ".json", cert.dump(2) + "\n");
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
  return certificates;
}

/// campaign/diff.json: every production core against the reference.
Table write_campaign(BundleFiles& b, std::uint64_t cases, std::uint64_t seed, bool& any_mismatch) {
  fs::create_directories(b.root / "campaign");
  progress("differential campaign, " + std::to_string(cases) + " cases per core, seed " + std::to_string(seed));
  const CampaignSummary campaign = run_campaign(make_bindings(), "all", cases, seed, Shard{0, 1}, 0, {});
  b.put("campaign/diff.json", campaign.to_json().dump(2) + "\n");
  Table table{{"core", "scalar", "match", "boundary", "mismatch", "max error [ulps]", "max error / tolerance"}, {}};
  for (const CoreSummary& r : campaign.results) {
    table.rows.push_back({r.core, r.scalar, std::to_string(r.match), std::to_string(r.boundary),
                          std::to_string(r.mismatch), fmt_double(r.max_error_ulps), fmt_double(r.max_error_ratio)});
  }
  any_mismatch = campaign.any_mismatch();
  return table;
}

/// scenarios/NAME/: every built-in scenario with the reference controller (docs/scenarios.md).
void write_scenarios(BundleFiles& b, ReportContent& report) {
  report.scenarios = Table{{"scenario", "impl", "metrics"}, {}};
  progress("scenarios (" + std::to_string(builtin_scenario_names().size()) + ", reference controller)");
  for (const std::string& name : builtin_scenario_names()) {
    const fs::path dir = b.root / "scenarios" / name;
    fs::create_directories(dir);
    const ScenarioConfig config = builtin_scenario(name);
    const ScenarioOutputs written =
        write_scenario_outputs(dir, config, run_scenario(config, Impl::kReference, kDefaultDigits),
                               kDefaultDigits, std::nullopt);
    for (const std::string& f : written.files) b.files.push_back("scenarios/" + name + "/" + f);
    std::string metrics;
    const Json metric_values = written.summary.value("metrics", Json::object());  // named: items() refers to it
    for (const auto& [key, value] : metric_values.items()) {
      metrics += (metrics.empty() ? "" : ", ") + key + " = " + (value.is_number_float() ? fmt_double(value.get<double>()) : value.dump());
    }
    if (written.summary.contains("warning")) metrics += ". WARNING: " + written.summary["warning"].get<std::string>();
    if (!written.plots.written) metrics += ". Plots skipped: " + written.plots.reason;
    report.scenarios.rows.push_back({name, "reference", metrics});
    std::vector<std::string> pngs;
    for (const std::string& f : written.plots.files) pngs.push_back("scenarios/" + name + "/" + f);
    report.figures.emplace_back(name, pngs);
  }
}

/// manifest.json: SHA-256 and size of every file, tool and library versions, seeds.
void write_manifest(const BundleFiles& b, std::uint64_t seed, std::uint64_t cases) {
  Json manifest{{"tool", "imsmc " + tool_version()}, {"versions", version_info()},
                {"seeds", {{"campaign", seed}}}, {"cases_per_core", cases}, {"files", Json::array()}};
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  manifest["created"] = stamp;  // the only field that differs between identical runs
  for (const std::string& f : b.files) {
    manifest["files"].push_back({{"path", f}, {"sha256", sha256_file((b.root / f).string())},
                                 {"bytes", fs::file_size(b.root / f)}});
  }
  write_file_atomic(b.root / "manifest.json", manifest.dump(2) + "\n");
}

}  // namespace

EvidenceOutcome write_evidence_bundle(const EvidenceRequest& request) {
  reference::ScopedDigits digits(kDefaultDigits);
  StagedDirectory out(request.out_dir, request.force);  // refuses a bad --out before any work
  const TraceabilityReport traceability = traceability_report_for(request.junit_path);  // a bad --junit: exit 2
  const CoverageSection coverage = CoverageSection::load(request.coverage_dir);  // a bad --coverage: exit 2
  const PilSection pil = PilSection::load(request.pil_dir);  // a bad --pil: exit 2
  BundleFiles b{out.staging()};
  EvidenceOutcome outcome;
  ReportContent report;
  report.seed = request.seed;
  report.cases = request.cases == 0 ? 200000 : request.cases;
  report.designs = write_designs(b);
  report.certificates = write_certificates(b, outcome.all_rechecked);
  report.campaign = write_campaign(b, report.cases, report.seed, outcome.any_mismatch);
  write_scenarios(b, report);
  for (const auto& [rel, text] : traceability.files) {
    fs::create_directories((b.root / rel).parent_path());
    b.put(rel, text);
  }
  report.requirements_markdown = traceability.markdown;
  report.requirements_html = traceability.html;
  if (!coverage.empty()) b.put("coverage.json", coverage.text());
  report.coverage_markdown = coverage.markdown();
  report.coverage_html = coverage.html();
  if (!pil.empty()) b.put("pil-report.json", pil.text());
  report.pil_markdown = pil.markdown();
  report.pil_html = pil.html();
  outcome.failed_target_runs = pil.failed_runs();
  progress("report and manifest");
  b.put("report.md", evidence::report_markdown(report));
  b.put("report.html", evidence::report_html(report));
  write_manifest(b, report.seed, report.cases);
  out.commit();
  outcome.files = b.files.size() + 1;
  return outcome;
}

}  // namespace imsmc::oracle
