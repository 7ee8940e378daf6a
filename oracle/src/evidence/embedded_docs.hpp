// The documents the evidence bundle carries, compiled in from docs/ by cmake/embed_text.cmake
// (oracle/CMakeLists.txt), so `imsmc evidence` does not depend on the working directory.
#ifndef IMSMC_ORACLE_SRC_EVIDENCE_EMBEDDED_DOCS_HPP
#define IMSMC_ORACLE_SRC_EVIDENCE_EMBEDDED_DOCS_HPP

#include <string>

namespace imsmc::oracle {

/// docs/requirements.json, byte for byte.
std::string embedded_requirements_json();
/// docs/tool-qualification.md, byte for byte.
std::string embedded_tool_qualification_md();

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_SRC_EVIDENCE_EMBEDDED_DOCS_HPP
