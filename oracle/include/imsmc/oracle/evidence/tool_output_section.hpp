// What the sections of the bundle read from a measuring tool's output (CoverageSection,
// PilSection) keep alike.
#ifndef IMSMC_ORACLE_EVIDENCE_TOOL_OUTPUT_SECTION_HPP
#define IMSMC_ORACLE_EVIDENCE_TOOL_OUTPUT_SECTION_HPP

#include <string>

namespace imsmc::oracle {

/// A section read from the file a tool wrote (scripts/coverage, scripts/pil): the file's bytes,
/// kept unchanged for the bundle, and the report's section rendered from what was validated in
/// them. Empty when the tool's option was not given: then it adds no text.
class ToolOutputSection {
 public:
  bool empty() const noexcept { return text_.empty(); }
  /// The bytes of the tool's file, unchanged (the bundle's copy).
  const std::string& text() const noexcept { return text_; }
  /// "## <heading>" with the table and the note saying what was measured, or "" when empty.
  const std::string& markdown() const noexcept { return markdown_; }
  /// The same section as HTML, or "" when empty.
  const std::string& html() const noexcept { return html_; }

 protected:
  std::string text_, markdown_, html_;
};

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_EVIDENCE_TOOL_OUTPUT_SECTION_HPP
