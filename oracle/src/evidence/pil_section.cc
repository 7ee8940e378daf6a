// `imsmc evidence --pil DIR`: DIR/pil-report.json (written by scripts/pil) validated, copied into
// the bundle unchanged, and summarised as a table in report.md / report.html.
#include "imsmc/oracle/evidence/pil_section.hpp"

#include <algorithm>
#include <cstdint>

#include "evidence_report.hpp"
#include "imsmc/oracle/deploy/core.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/io/text.hpp"
#include "imsmc/reference/errors.hpp"
#include "tool_output.hpp"

namespace imsmc::oracle {
namespace {

constexpr std::size_t kMaxRuns = 1000;
const char* const kCores[] = {core_name(Core::kPrSectorDiscrete), core_name(Core::kPrSectorContinuous),
                              core_name(Core::kBlockControl), core_name(Core::kFluxLoadObserver),
                              core_name(Core::kMotorDiscrete)};

const char* const kPilHeading = "Target-in-the-loop (Cortex-M under QEMU)";
const char* const kPilNote =
    "Measured by scripts/pil under qemu-system-arm -icount (docs/target.md): each production core built for the "
    "Cortex-M4 (float) and Cortex-M7 (double) with -ffp-contract=off and fast, its trace judged by imsmc check "
    "(the motor model by pil_motor_check). Instruction counts are executed instructions, not cycles; sizes from "
    "arm-none-eabi-size and -fstack-usage. The verdict is re-derived here from the counts: pass means no "
    "mismatch and the fault injection's trace mismatched. The measured file: pil-report.json.";

std::uint64_t count(const Json& object, const char* key, const std::string& path) {
  const Json& v = require(object, key, path);
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0)) {
    throw InputError("wrong_type", join_path(path, key), "expected a non-negative integer, got " + sanitize_text(v.dump(), 60));
  }
  return v.get<std::uint64_t>();
}

std::string one_of(const Json& object, const char* key, const std::string& path, std::vector<std::string> allowed) {
  const Json& v = require(object, key, path);
  if (!v.is_string() || std::find(allowed.begin(), allowed.end(), v.get<std::string>()) == allowed.end()) {
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw InputError("invalid_value", join_path(path, key), "expected one of " + list + ", got " + sanitize_text(v.dump(), 60));
  }
  return v.get<std::string>();
}

// One run as a table row, and whether its verdict (re-derived from the counts) is a pass.
std::vector<std::string> run_row(const Json& run, const std::string& path, bool& pass) {
  require_object(run, path);
  const std::string core = one_of(run, "core", path, {std::begin(kCores), std::end(kCores)});
  const std::string target = one_of(run, "target", path, {"cortex-m4", "cortex-m7"});
  const std::string scalar = one_of(run, "scalar", path, {target == "cortex-m4" ? "float" : "double"});
  const std::string contract = one_of(run, "fp_contract", path, {"off", "fast"});
  const std::uint64_t rows = count(run, "rows_judged", path), match = count(run, "match", path),
                      boundary = count(run, "boundary", path), mismatch = count(run, "mismatch", path);
  if (match + boundary + mismatch != rows || rows == 0) {
    throw InputError("inconsistent", join_path(path, "rows_judged"),
                     "match + boundary + mismatch must equal rows_judged (> 0)");
  }
  const std::string insns_path = join_path(path, "insns_per_step");
  const Json& insns = require(run, "insns_per_step", path);
  require_object(insns, insns_path);
  const std::uint64_t lo = count(insns, "min", insns_path), med = count(insns, "median", insns_path),
                      hi = count(insns, "max", insns_path);
  if (!(lo <= med && med <= hi)) throw InputError("inconsistent", insns_path, "expected min <= median <= max");
  const std::string fault_path = join_path(path, "fault_injection");
  const Json& fault = require(run, "fault_injection", path);
  require_object(fault, fault_path);
  const bool caught = count(fault, "mismatch", fault_path) > 0;  // re-derived, not the file's "caught"
  pass = mismatch == 0 && caught;
  return {core, target, scalar, contract, std::to_string(match), std::to_string(boundary), std::to_string(mismatch),
          std::to_string(lo) + " / " + std::to_string(med) + " / " + std::to_string(hi),
          std::to_string(count(run, "text_bytes", path)), std::to_string(count(run, "data_bytes", path)),
          std::to_string(count(run, "stack_bytes", path)), caught ? "caught" : "NOT caught", pass ? "pass" : "FAIL"};
}

evidence::Table pil_table(const std::vector<std::vector<std::string>>& rows) {
  return evidence::Table{{"core", "target", "scalar", "fp_contract", "match", "boundary", "mismatch",
                          "instructions per step (min / median / max)", "text [B]", "data [B]", "stack [B]",
                          "fault injection (gain x (1 + 2^-12))", "verdict"},
                         rows, "pil", 4};
}

}  // namespace

PilSection PilSection::load(const std::string& dir) {
  PilSection section;
  if (dir.empty()) return section;
  std::vector<std::vector<std::string>> rows;
  section.text_ = evidence::read_tool_output(dir, "--pil", "pil-report.json", "scripts/pil", [&](const Json& doc) {
    require_object(doc, "");
    const Json& runs = require(doc, "runs");
    if (!runs.is_array() || runs.empty() || runs.size() > kMaxRuns) {
      throw InputError("wrong_type", "runs", "expected an array of 1 to " + std::to_string(kMaxRuns) + " runs");
    }
    for (std::size_t i = 0; i < runs.size(); ++i) {
      bool pass = false;
      rows.push_back(run_row(runs[i], "runs[" + std::to_string(i) + "]", pass));
      if (!pass) ++section.failed_;
    }
  });
  evidence::render_tool_section(section.markdown_, section.html_, kPilHeading, pil_table(rows), kPilNote);
  return section;
}

}  // namespace imsmc::oracle
