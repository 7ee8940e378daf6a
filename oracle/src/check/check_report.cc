// The reports of `imsmc check` (docs/cli.md, "check"): the JSON report and its JUnit XML form.
#include <cstdint>
#include <string>

#include "imsmc/oracle/check/trace_check.hpp"
#include "row_proof.hpp"

namespace imsmc::oracle {
namespace {

/// Text safe inside XML 1.0 attributes and elements.
std::string xml_text(const std::string& text) {
  std::string out;
  for (char c : printable(text)) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

/// The `rigorous summary` testcase of a --rigorous report (failing when any row is a proved
/// mismatch, the message naming the first).
std::string rigorous_testcase(const Json& report) {
  const Json& r = report["rigorous"];
  const auto proved = r["proved_mismatch"].get<std::uint64_t>();
  std::string x = "    <testcase classname=\"" + xml_text(report["core"].get<std::string>()) +
                  "\" name=\"rigorous summary\">\n";
  if (proved > 0) {
    const Json& first = r["proved_mismatches"].front();
    const std::string message = std::to_string(proved) + " of " + report["rows"].dump() +
                                " rows are proved mismatches; first k=" + first["k"].dump() + " line " +
                                first["line"].dump() + " " + first["field"].get<std::string>();
    x += "      <failure message=\"" + xml_text(message) + "\">" + xml_text(first.dump(2)) + "</failure>\n";
  }
  return x + "    </testcase>\n";
}

/// JUnit XML: one testsuite for the trace, one failing testcase per listed mismatch and a
/// summary testcase (failing when any row mismatches); with --rigorous a `rigorous summary`.
std::string junit_xml(const Json& report) {
  const auto mismatches = report["mismatch"].get<std::uint64_t>();
  const Json& listed = report["mismatches"];
  const bool rigorous = report.contains("rigorous");
  const bool proved_mismatch = rigorous && report["rigorous"]["proved_mismatch"].get<std::uint64_t>() > 0;
  const std::string suite = "imsmc check " + report["trace"].get<std::string>();
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n";
  x += "  <testsuite name=\"" + xml_text(suite) + "\" tests=\"" + std::to_string(listed.size() + 1 + (rigorous ? 1 : 0)) +
       "\" failures=\"" + std::to_string(listed.size() + (mismatches > 0 ? 1 : 0) + (proved_mismatch ? 1 : 0)) +
       "\" errors=\"0\">\n";
  for (const Json& m : listed) {
    const std::string name = "k=" + m["k"].dump() + " line " + m["line"].dump() + " " + m["field"].get<std::string>();
    const std::string message = m["field"].get<std::string>() + ": external " + m["external"].get<std::string>() +
                                ", reference " + m["reference"].get<std::string>() + ", tolerance " +
                                m["tolerance"].get<std::string>() + " (" + m["tolerance_kind"].get<std::string>() + ")";
    x += "    <testcase classname=\"" + xml_text(report["core"].get<std::string>()) + "\" name=\"" + xml_text(name) +
         "\">\n      <failure message=\"" + xml_text(message) + "\">" + xml_text(m.dump(2)) +
         "</failure>\n    </testcase>\n";
  }
  x += "    <testcase classname=\"" + xml_text(report["core"].get<std::string>()) + "\" name=\"summary\">\n";
  if (mismatches > 0) {
    x += "      <failure message=\"" + xml_text(std::to_string(mismatches) + " of " + report["rows"].dump() +
                                                " rows mismatch") + "\"/>\n";
  }
  x += "    </testcase>\n";
  if (rigorous) x += rigorous_testcase(report);
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}


Json check_report(const std::string& spec_path, const TraceReader& reader, const std::string& scalar,
                  const std::string& law, const TraceCheck& checked) {
  const TraceTally& tally = checked.tally;
  Json report{{"spec", printable(spec_path)},
              {"trace", reader.name()},
              {"scalar", scalar},
              {"law", law},
              {"core", checked.trace_kind},
              {"rows", tally.match + tally.boundary + tally.mismatch},
              {"match", tally.match},
              {"boundary", tally.boundary},
              {"mismatch", tally.mismatch},
              {"max_error_ulps", tally.max_error_ulps},
              {"mismatches_listed", tally.mismatches.size()},
              {"mismatches", tally.mismatches},
              {"first_mismatch", tally.mismatches.empty() ? Json(nullptr) : tally.mismatches.front()},
              {"ignored_columns", reader.ignored_columns(checked.used_columns)}};
  if (checked.rigorous) report["rigorous"] = row_proof::rigorous_report(tally, scalar);
  return report;
}

}  // namespace imsmc::oracle
