// The contract every fuzz harness checks: a parser either succeeds or throws imsmc::InputError,
// whatever reaches the user (the result, or the {"error": ...} object built from the
// InputError) can be dumped as JSON, and error messages carry no library exception text.
// Anything else is a finding: the harness prints what happened and aborts, which libFuzzer
// records as a crash and the replay test as a failure.
#ifndef IMSMC_TESTS_FUZZ_FUZZ_CONTRACT_HPP
#define IMSMC_TESTS_FUZZ_FUZZ_CONTRACT_HPP

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <string>
#include <string_view>

#include "imsmc/oracle/io/contract.hpp"
#include "imsmc/oracle/io/spec_io.hpp"  // kDefaultDigits
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::fuzz {

/// A harness's entry point: libFuzzer's calling convention.
using TargetEntry = int (*)(const std::uint8_t* data, std::size_t size);

/// The corpus replayer's targets by name (replay_main.cc: every target in one executable).
inline std::map<std::string, TargetEntry>& replay_targets() {
  static std::map<std::string, TargetEntry> targets;
  return targets;
}
inline bool register_replay_target(const char* name, TargetEntry entry) {
  replay_targets()[name] = entry;
  return true;
}

/// The entry point of a fuzz target, written in the harness's own namespace and followed by its
/// body: libFuzzer's LLVMFuzzerTestOneInput in the fuzzing build; in the default build's corpus
/// replayer (IMSMC_FUZZ_REPLAY), a function registered under the target's name.
#ifdef IMSMC_FUZZ_REPLAY
#define IMSMC_FUZZ_TARGET(name)                                                                \
  int one_input(const std::uint8_t* data, std::size_t size);                                   \
  [[maybe_unused]] const bool registered = ::imsmc::fuzz::register_replay_target(name, &one_input); \
  int one_input(const std::uint8_t* data, std::size_t size)
#else
#define IMSMC_FUZZ_TARGET(name) extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
#endif

/// The input under test (set by each harness): messages may quote it, so text found in the
/// input is not held against a message.
inline std::string_view& current_input() {
  static std::string_view input;
  return input;
}
inline void set_current_input(const std::uint8_t* data, std::size_t size) {
  current_input() = std::string_view(reinterpret_cast<const char*>(data), size);
}

/// The start of a harness that reads its input as text at the CLI's default precision: records
/// the input, sets kDefaultDigits once (as the CLI does before reading anything) and returns the
/// bytes as text.
inline std::string text_input_at_default_digits(const std::uint8_t* data, std::size_t size) {
  set_current_input(data, size);
  static const reference::ScopedDigits digits(oracle::kDefaultDigits);
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Prints the finding and aborts (never returns).
[[noreturn]] inline void report_finding(const char* target, const std::string& what) {
  std::fprintf(stderr, "imsmc fuzz finding [%s]: %s\n", target, what.c_str());
  std::fflush(stderr);
  std::abort();
}

/// Dumps `j` as the CLI would (strict UTF-8); a throw is a finding.
inline void require_dumpable(const char* target, const oracle::Json& j, const char* what) {
  try {
    (void)j.dump();
  } catch (const std::exception& e) {
    report_finding(target, std::string(what) + " cannot be dumped as JSON: " + e.what());
  }
}

/// The CLI's answer to an InputError is its error object on stdout: it must dump, and speak in
/// the user's terms (no nlohmann exception text such as "[json.exception.type_error.302]").
inline void require_reportable(const char* target, const InputError& e) {
  require_dumpable(target, oracle::error_object(e.code(), e.field(), e.message()), "the error object");
  constexpr std::string_view kLibraryText = "json.exception.";
  if (e.message().find(kLibraryText) != std::string::npos &&
      current_input().find(kLibraryText) == std::string_view::npos) {
    report_finding(target, "library exception text in the error message: " + e.code() + " " + e.message());
  }
}

/// Runs `parse`; returns true when it succeeded, false on an InputError (whose error object must
/// dump). Any other exception is a finding. `numerical_ok` also accepts a NumericalError (exit 3
/// is the contract's answer to a numerical method that fails on valid input).
template <typename F>
bool expect_success_or_input_error(const char* target, F&& parse, bool numerical_ok = false) {
  try {
    parse();
    return true;
  } catch (const InputError& e) {
    require_reportable(target, e);
    return false;
  } catch (const NumericalError& e) {
    if (numerical_ok) return false;
    report_finding(target, std::string("NumericalError escaped a parser: ") + e.what());
  } catch (const std::exception& e) {
    report_finding(target, std::string("exception other than InputError: ") + e.what());
  } catch (...) {
    report_finding(target, "non-standard exception");
  }
}

/// The body of a harness whose input is text: records the input, and runs `body(text)` under
/// expect_success_or_input_error. Returns libFuzzer's 0.
template <typename F>
int run_text_target(const char* target, const std::uint8_t* data, std::size_t size, F&& body) {
  set_current_input(data, size);
  const std::string text(reinterpret_cast<const char*>(data), size);
  expect_success_or_input_error(target, [&] { body(text); });
  return 0;
}

}  // namespace imsmc::fuzz

#endif  // IMSMC_TESTS_FUZZ_FUZZ_CONTRACT_HPP
