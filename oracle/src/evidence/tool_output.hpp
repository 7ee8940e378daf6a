// Private to the evidence room: reading the output a tool wrote for the bundle (scripts/coverage's
// coverage.json, scripts/pil's pil-report.json), with the same boundary checks for each.
#ifndef IMSMC_ORACLE_SRC_EVIDENCE_TOOL_OUTPUT_HPP
#define IMSMC_ORACLE_SRC_EVIDENCE_TOOL_OUTPUT_HPP

#include <filesystem>
#include <string>
#include <system_error>

#include "evidence_report.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/io/text.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle::evidence {

/// The text of DIR/FILE, which `producer` (e.g. "scripts/pil") wrote and `option` (e.g. "--pil")
/// names, after `validate(json)` accepted its exact JSON.
/// @throws InputError("io_error", option, ...) when DIR is not a directory; the read errors of
///         read_input_file (bounded at kMaxJsonTextBytes); and the errors of parsing and of
///         `validate` with their field kept and the file named in the message.
template <typename Validate>
std::string read_tool_output(const std::string& dir, const char* option, const char* file, const char* producer,
                             Validate&& validate) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError("io_error", option,
                     sanitize_text(dir, 300) + ": not a directory (expected the --out directory of " + producer + ")");
  }
  const std::string path = (std::filesystem::path(dir) / file).string();
  std::string text = read_input_file(path, kMaxJsonTextBytes);
  try {
    validate(parse_json_exact(text));
  } catch (const InputError& e) {
    // The field stays the JSON path inside the file; the message names the file.
    throw InputError(e.code(), e.field(), sanitize_text(path, 300) + ": " + e.message());
  }
  return text;
}

/// Renders a tool's section of report.md and of report.html: its heading, its table and the note
/// saying what was measured.
inline void render_tool_section(std::string& markdown, std::string& html, const std::string& heading,
                                const Table& table, const char* note) {
  markdown = "\n## " + heading + "\n\n" + table.markdown() + "\n" + note + "\n";
  html = "<h2>" + heading + "</h2>\n" + table.html() + "<p>" + html_escape(note) + "</p>\n";
}

}  // namespace imsmc::oracle::evidence

#endif  // IMSMC_ORACLE_SRC_EVIDENCE_TOOL_OUTPUT_HPP
