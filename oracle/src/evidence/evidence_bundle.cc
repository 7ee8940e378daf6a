// The evidence bundle of `imsmc evidence --out DIR [--seed S] [--cases N]`:
//
// DIR/designs/*.json      design records of every default configuration (50 digits)
// DIR/gains/*             deployment gains (JSON + C++ header) for float and double
// DIR/campaign/diff.json  differential campaign of every production core against the reference
// DIR/certificates/*.json exact-rational certificates of the deployed gains (float, double),
//                         each re-checked by the kernel from its own JSON before it is listed
// DIR/scenarios/NAME/*    every built-in scenario with the reference controller: trace.csv,
//                         summary.json, plots.gp and the PNG figures; overlay/ (controller
//                         scenarios): production float and double against the MpDyn reference
// DIR/report.md, .html    the verdict, designs, errata, findings, certificates with every
//                         obligation, the campaign with its tolerance rules and boundary share,
//                         scenarios with their figures, traceability: the prose of
//                         docs/report/report.md with the run's numbers (report_template.hpp)
// DIR/coverage.json       with --coverage C: C/coverage.json of scripts/coverage, unchanged (its
//                         table in the report)
// DIR/manifest.json       SHA-256 of every file, tool version, git commit of its source, build
//                         type, compiler and library versions, seeds
// The bundle is built in a staging directory and renamed into place: a failed run leaves
// nothing. Same inputs give the same bytes, except manifest.json's "created" timestamp.
#include "imsmc/oracle/evidence/evidence_bundle.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <iterator>

#include <openssl/opensslv.h>

#include "evidence/embedded_docs.hpp"
#include "evidence_report.hpp"
#include "report_values.hpp"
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
#include "imsmc/oracle/scenarios/overlay.hpp"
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
  Table designs{{"configuration", "law", "key results", "residual"}, {}, "design", 1};
  progress("design records and deployment gains of " + std::to_string(std::size(kDefaults)) + " configurations");
  for (const DefaultConfig& c : kDefaults) {
    const Json spec = parse_json_exact(c.spec);
    const std::string spec_hash = sha256_hex(c.spec);
    const Deployment deployment = deploy(spec, spec_hash);  // designed once: the record is its design's
    const Json record = design_record(deployment.design);
    b.put(std::string("designs/") + c.name + ".json", record.dump(2) + "\n");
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
/// JSON alone; their table and every obligation's row go to the report.
evidence::CertificateTally write_certificates(BundleFiles& b, ReportContent& report) {
  report.certificates = Table{{"configuration", "scalar", "proved", "refuted", "unknown", "re-checked", "refuted obligations"},
                              {}, "certificate", 2};
  report.obligations = Table{{"configuration", "scalar", "obligation", "equation", "status", "epsilon", "rho"},
                             {}, "obligation", 3};
  evidence::CertificateTally tally;
  fs::create_directories(b.root / "certificates");
  progress("exact certificates (" + std::to_string(2 * std::size(kDefaults)) + ", each re-checked by the kernel)");
  for (const DefaultConfig& c : kDefaults) {
    for (const char* scalar : {"float", "double"}) {
      const Json cert = prove_certificate(parse_json_exact(c.spec), sha256_hex(c.spec), scalar);
      const Json recheck = recheck_report(cert);
      b.put(std::string("certificates/") + c.name + "." + scalar + ".json", cert.dump(2) + "\n");
      evidence::add_certificate(c.name, scalar, cert, recheck["rechecked"].get<bool>(), report, tally);
    }
  }
  return tally;
}

/// campaign/diff.json: every production core against the reference.
CampaignSummary write_campaign(BundleFiles& b, ReportContent& report) {
  fs::create_directories(b.root / "campaign");
  progress("differential campaign, " + std::to_string(report.cases) + " cases per core, seed " +
           std::to_string(report.seed));
  CampaignSummary campaign = run_campaign(make_bindings(), "all", report.cases, report.seed, Shard{0, 1}, 0, {});
  b.put("campaign/diff.json", campaign.to_json().dump(2) + "\n");
  evidence::add_campaign(campaign, report);
  return campaign;
}

/// scenarios/NAME/overlay/: the production cores in float and double against the reference laws
/// at MpDyn (scenarios/overlay.hpp): figures, deviation.json, and a row per scalar in the table.
/// Returns the number of figures it added.
std::size_t write_overlay(BundleFiles& b, ReportContent& report, const std::string& name, const ScenarioConfig& config) {
  const std::string rel = "scenarios/" + name + "/overlay/";
  const OverlayOutputs ov = write_overlay_outputs(b.root / rel, config, run_overlay(config, kDefaultDigits));
  for (const std::string& f : ov.files) b.files.push_back(rel + f);
  for (const char* impl : {"double", "float"}) {
    report.scenarios.rows.push_back({name, std::string(impl) + " vs reference_mpdyn", overlay_summary(ov.deviations, impl)});
  }
  std::vector<std::string> pngs;
  for (const std::string& f : ov.plots.files) pngs.push_back(rel + f);
  report.figures.emplace_back(name + ": production (float, double) against the reference", pngs);
  return pngs.size();
}

/// scenarios/NAME/: every built-in scenario with the reference controller (docs/scenarios.md).
void write_scenarios(BundleFiles& b, ReportContent& report, evidence::RunCounts& counts) {
  report.scenarios = Table{{"scenario", "impl", "metrics"}, {}, "scenario", 2};
  progress("scenarios (" + std::to_string(builtin_scenario_names().size()) +
           ", reference controller; production float and double against the reference at MpDyn)");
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
    counts.scenario_warnings += written.summary.contains("warning");
    if (written.summary.contains("warning")) metrics += ". WARNING: " + written.summary["warning"].get<std::string>();
    if (!written.plots.written) metrics += ". Plots skipped: " + written.plots.reason;
    report.scenarios.rows.push_back({name, "reference", metrics});
    std::vector<std::string> pngs;
    for (const std::string& f : written.plots.files) pngs.push_back("scenarios/" + name + "/" + f);
    counts.figures += pngs.size();
    counts.scenario_seeds[name] = config.seed;
    report.figures.emplace_back(name, pngs);
    if (scenario_has_controller(config)) counts.figures += write_overlay(b, report, name, config);
  }
  counts.scenarios = builtin_scenario_names().size();
}

/// manifest.json: SHA-256 and size of every file, the tool, its source and build, the compiler
/// and library versions, seeds.
void write_manifest(const BundleFiles& b, std::uint64_t seed, std::uint64_t cases, const Json& scenario_seeds) {
  Json versions = version_info();
  versions["openssl"] = OPENSSL_VERSION_TEXT;
  Json manifest{{"tool", "imsmc " + tool_version()},
                {"source", {{"git_commit", build_source_commit()}, {"git_tree", build_source_tree()}}},
                {"build_type", build_type()},
                {"versions", versions},
                {"seeds", {{"campaign", seed}, {"scenarios", scenario_seeds}}},
                {"cases_per_core", cases},
                {"files", Json::array()}};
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
  report.root = b.root;
  report.designs = write_designs(b);
  const evidence::CertificateTally tally = write_certificates(b, report);
  outcome.all_rechecked = tally.all_rechecked;
  const CampaignSummary campaign = write_campaign(b, report);
  outcome.any_mismatch = campaign.any_mismatch();
  evidence::RunCounts counts;
  counts.designs = std::size(kDefaults);
  write_scenarios(b, report, counts);
  evidence::add_scenario_values(report);
  for (const auto& [rel, text] : traceability.files) {
    fs::create_directories((b.root / rel).parent_path());
    b.put(rel, text);
  }
  report.requirements = {traceability.markdown, traceability.html};
  if (!coverage.empty()) b.put("coverage.json", coverage.text());
  report.coverage = {coverage.markdown(), coverage.html()};
  if (!pil.empty()) b.put("pil-report.json", pil.text());
  report.pil = {pil.markdown(), pil.html()};
  outcome.failed_target_runs = counts.failed_target_runs = pil.failed_runs();
  outcome.report_pass = evidence::add_verdict(tally, campaign, counts, report);
  progress("report and manifest");
  b.put("report.md", evidence::report_markdown(report));
  b.put("report.html", evidence::report_html(report));
  write_manifest(b, report.seed, report.cases, counts.scenario_seeds);
  out.commit();
  outcome.files = b.files.size() + 1;
  return outcome;
}

}  // namespace imsmc::oracle
