// The documents the evidence bundle carries, compiled in from docs/ by cmake/embed_text.cmake
// (oracle/CMakeLists.txt), so `imsmc evidence` does not depend on the working directory, and the
// build facts cmake/build_info.cmake records.
#ifndef IMSMC_ORACLE_SRC_EVIDENCE_EMBEDDED_DOCS_HPP
#define IMSMC_ORACLE_SRC_EVIDENCE_EMBEDDED_DOCS_HPP

#include <string>

namespace imsmc::oracle {

/// docs/requirements.json, byte for byte.
std::string embedded_requirements_json();
/// docs/tool-qualification.md, byte for byte.
std::string embedded_tool_qualification_md();
/// docs/report/report.md, byte for byte: the prose of report.md and report.html
/// (report_template.hpp).
std::string embedded_report_template();

// What cmake/build_info.cmake recorded at build time.
/// The git commit the tool was built from (40 hex digits), or "unknown".
std::string build_source_commit();
/// "clean" (the tracked files were those of the commit), "modified" or "unknown".
std::string build_source_tree();
/// The CMake build type (e.g. "Release").
std::string build_type();

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_SRC_EVIDENCE_EMBEDDED_DOCS_HPP
