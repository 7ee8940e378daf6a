// report.md and report.html of the evidence bundle, from one ReportContent (evidence_report.hpp).
#include "evidence_report.hpp"

#include <sstream>

#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/oracle/io/version_info.hpp"
#include "imsmc/reference/numeric_io.hpp"

namespace imsmc::oracle::evidence {
namespace {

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
    {"[P1 (11)-(24)] general PR-sliding sector", "reference::general_sector", "(design only)",
     "tests/laws/general_sector*, eval sector.general"},
    {"[P1 field weakening] flux reference above rated speed", "reference::field_weakening_flux_reference",
     "production::field_weakening_flux_reference", "tests/models/field_weakening*, eval foc.flux_reference"},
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
    "[P1 errata 14]: the discrete sector is not a subset of the continuous one (sec. 5.1), not even on the "
    "paper's design; it approaches it at O(Ts) (tests/laws/sector_sampling_test.cc).",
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

}  // namespace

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

std::string Table::markdown() const {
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

std::string Table::html() const {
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

std::string report_markdown(const ReportContent& c) {
  Table trace{{"paper equation", "reference", "production", "tests"}, {}};
  for (const Trace& t : kTraceability) trace.rows.push_back({t.equation, t.reference, t.production, t.tests});
  std::ostringstream md;
  md << "# imsmc evidence bundle\n\nTool: imsmc " << tool_version() << ". Campaign seed " << c.seed << ", "
     << c.cases << " cases per core. Reference at " << kDefaultDigits
     << " digits (designs) and float128 (campaign).\n\n## Designs of the default configurations\n\n"
     << c.designs.markdown() << "\nFull records: `designs/`. Deployment gains (rounded once from the reference): `gains/`.\n\n"
     << "## Errata of the papers (docs/equations.md [P1 errata], [P2 errata])\n\n";
  for (const char* e : kErrata) md << "- " << e << "\n";
  md << "\n## Findings against the preliminary checks of docs/equations.md (measured by this tool)\n\n";
  for (const char* f : kSpecFindings) md << "- " << f << "\n";
  md << "\n## Certificates of the deployed gains (exact rational arithmetic)\n\n" << c.certificates.markdown()
     << "\nEach certificate (`certificates/`) carries its exact inputs and was re-checked by the kernel from "
        "the JSON alone (`imsmc prove --recheck FILE`). Paper 1's own continuous configuration is refuted on "
        "the gain hypothesis ([P1 (40)]); the obligations and their derivations: `proofs/docs/`.\n";
  md << "\n## Differential campaign (production against reference)\n\n" << c.campaign.markdown()
     << "\nEvery sample is `match`, `boundary` (a decision margin inside its rounding sensitivity: either "
        "branch accepted) or `mismatch`. Tolerances are derived from each core's error budget; see "
        "`campaign/diff.json` for the worst samples with their inputs as hex floats.\n\n"
     << "## Scenarios (reference controller)\n\n" << c.scenarios.markdown() << "\n";
  for (const auto& [name, pngs] : c.figures) {
    if (pngs.empty()) continue;
    md << "### " << name << "\n\n";
    for (const std::string& png : pngs) md << "![" << png << "](" << png << ")\n";
    md << "\n";
  }
  md << "## Traceability\n\n" << trace.markdown() << c.requirements_markdown << c.coverage_markdown << c.pil_markdown;
  return md.str();
}

std::string report_html(const ReportContent& c) {
  Table trace{{"paper equation", "reference", "production", "tests"}, {}};
  for (const Trace& t : kTraceability) trace.rows.push_back({t.equation, t.reference, t.production, t.tests});
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>imsmc evidence</title></head><body>\n"
       << "<h1>imsmc evidence bundle</h1>\n<p>Tool: imsmc " << tool_version() << ". Campaign seed " << c.seed
       << ", " << c.cases << " cases per core.</p>\n<h2>Designs</h2>\n" << c.designs.html() << "<h2>Errata</h2>\n<ul>\n";
  for (const char* e : kErrata) html << "<li>" << html_escape(e) << "</li>\n";
  html << "</ul>\n<h2>Findings against the preliminary checks of docs/equations.md</h2>\n<ul>\n";
  for (const char* f : kSpecFindings) html << "<li>" << html_escape(f) << "</li>\n";
  html << "</ul>\n<h2>Certificates</h2>\n" << c.certificates.html() << "<h2>Differential campaign</h2>\n"
       << c.campaign.html() << "<h2>Scenarios (reference controller)</h2>\n" << c.scenarios.html();
  for (const auto& [name, pngs] : c.figures) {
    if (pngs.empty()) continue;
    html << "<h3>" << html_escape(name) << "</h3>\n<p>";
    for (const std::string& png : pngs) html << "<img src=\"" << png << "\" alt=\"" << png << "\" width=\"480\">\n";
    html << "</p>\n";
  }
  html << "<h2>Traceability</h2>\n" << trace.html() << c.requirements_html << c.coverage_html << c.pil_html << "</body></html>\n";
  return html.str();
}

}  // namespace imsmc::oracle::evidence
