// `imsmc`: the command-line front of the oracle. Parses options, maps errors to the contract's
// exit codes and JSON error object (docs/cli.md, "Common rules").
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <cstdio>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "imsmc/oracle/cli/commands.hpp"
#include "imsmc/oracle/diff/diff.hpp"
#include "imsmc/oracle/evidence/evidence_verify.hpp"
#include "imsmc/oracle/io/contract.hpp"
#include "imsmc/oracle/io/text.hpp"
#include "imsmc/oracle/io/version_info.hpp"
#include "imsmc/oracle/scenarios/scenarios.hpp"
#include "imsmc/reference/errors.hpp"

namespace {

using namespace imsmc::oracle;

int report_error(int exit_code, const std::string& code, const std::string& field,
                 const std::string& message) {
  const Json error = error_object(code, field, message);  // sanitised: one line, valid UTF-8
  std::cout << error.dump() << std::endl;
  const std::string& safe_field = error["error"]["field"].get_ref<const std::string&>();
  std::cerr << "imsmc: error: " << (safe_field.empty() ? "" : safe_field + ": ")
            << error["error"]["message"].get_ref<const std::string&>() << std::endl;
  return exit_code;
}

// CLI11's parse messages name the option; strip its internal prefixes and keep one line.
std::string usage_message(const CLI::ParseError& e) {
  std::string message = e.what();
  std::replace(message.begin(), message.end(), '\n', ' ');
  return message;
}

// `imsmc help [SUB]`: the same text as `imsmc SUB --help`.
int print_help(const CLI::App& app, const std::vector<std::string>& topic) {
  // app.help() would delegate to the selected subcommand (here: help itself).
  if (topic.empty()) {
    std::cout << app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal);
    return kExitOk;
  }
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->get_name() == topic.front() && sub->get_name() != "help") {
      std::cout << sub->help(app.get_name());
      return kExitOk;
    }
  }
  return report_error(kExitInvalidInput, "usage", "help", "unknown subcommand \"" + sanitize_text(topic.front(), 100) +
                                                             "\" (imsmc --help lists them)");
}

// A non-negative integer within [0, max], read strictly: CLI11 would wrap "-3" to 2^64 - 3 and
// clamp 2^64 to 2^64 - 1 (an unbounded run), and its range check prints a 309-digit bound.
CLI::Validator integer_up_to(std::uint64_t max) {
  return CLI::Validator(
      [max](std::string& text) -> std::string {
        const bool digits = !text.empty() && text.size() <= 20 &&
                            std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
        if (digits) {
          errno = 0;
          const unsigned long long value = std::strtoull(text.c_str(), nullptr, 10);
          if (errno == 0 && value <= max) return {};
        }
        return "expected an integer from 0 to " + std::to_string(max) + ", got \"" + sanitize_text(text, 40) + "\"";
      },
      "INT in [0, " + std::to_string(max) + "]");
}

void add_digits_option(CLI::App* cmd, unsigned& digits) {
  cmd->add_option("--digits", digits, "Decimal digits of the reference arithmetic")
      ->check(CLI::Range(kMinDigits, kMaxDigits))
      ->capture_default_str();
}

// "HEADING:" and one name a line: docs/cli.md "Names" holds the same lists (tests/docs checks).
std::string name_list(const std::string& heading, const std::vector<std::string>& names) {
  std::string text = heading + ":";
  for (const std::string& name : names) text += "\n  " + name;
  return text;
}

// The cores `diff --law` accepts, in the registry's order (each core has a float and a double binding).
std::vector<std::string> diff_core_names() {
  std::vector<std::string> names;
  for (const auto& binding : make_bindings()) {
    if (std::find(names.begin(), names.end(), binding->core()) == names.end()) names.push_back(binding->core());
  }
  return names;
}

// The options of every subcommand, filled by CLI11 while parsing.
struct CommandLine {
  DesignOptions design;
  EvalOptions eval;
  SimulateOptions simulate;
  CheckOptions check;
  DiffOptions diff;
  ProveOptions prove;
  EvidenceOptions evidence;
  std::vector<std::string> help_topic;
  CLI::App* design_cmd = nullptr;
  CLI::App* evidence_cmd = nullptr;
  CLI::Option* diff_law = nullptr;  ///< its help lists the cores, filled only when help is shown
};

CLI::App* add_design_command(CLI::App& app, DesignOptions& o) {
  CLI::App* design_cmd = app.add_subcommand("design", "Design record of one law from a spec (JSON)");
  design_cmd->add_option("SPEC", o.spec_path, "Spec file (JSON)")->required();
  add_digits_option(design_cmd, o.digits);
  design_cmd->add_option("--emit-gains", o.emit_gains, "Write deployment Gains (JSON)");
  design_cmd->add_option("--emit-header", o.emit_header, "Write deployment Gains (C++ header)");
  design_cmd->add_option("--scalar", o.scalar, "Scalar of the emitted gains")
      ->check(CLI::IsMember({"float", "double"}))
      ->capture_default_str();
  design_cmd->add_option("--header-namespace", o.header_namespace,
                         "C++ namespace of the emitted header (give each header its own to include several)")
      ->capture_default_str();
  design_cmd->add_option("--lang", o.lang, "Language of the emitted header: cpp, or c (C99, imsmc/production_c.h)")
      ->check(CLI::IsMember({"cpp", "c"}))
      ->capture_default_str();
  return design_cmd;
}

CLI::App* add_eval_command(CLI::App& app, EvalOptions& o) {
  CLI::App* eval_cmd = app.add_subcommand("eval", "Evaluation service: JSON Lines requests on stdin");
  add_digits_option(eval_cmd, o.digits);
  return eval_cmd;
}

CLI::App* add_simulate_command(CLI::App& app, SimulateOptions& o) {
  CLI::App* simulate_cmd = app.add_subcommand("simulate", "Run a paper scenario or a scenario file");
  simulate_cmd->add_option("SCENARIO", o.scenario,
                           "Scenario file (JSON) or built-in name. " +
                               name_list("Built-in scenarios", builtin_scenario_names()))
      ->required();
  simulate_cmd->add_option("--out", o.out_dir,
                           "Output directory (a new one, or one imsmc wrote before; see --force)")
      ->capture_default_str();
  simulate_cmd->add_flag("--force", o.force, "Replace an existing --out directory that imsmc did not write");
  simulate_cmd->add_option("--impl", o.impl,
                            "Controller: reference (double), reference_float128, reference_mpdyn (--digits), "
                            "or the production cores double / float")
      ->check(CLI::IsMember({"reference", "reference_float128", "reference_mpdyn", "double", "float"}))
      ->capture_default_str();
  add_digits_option(simulate_cmd, o.digits);
  return simulate_cmd;
}

CLI::App* add_check_command(CLI::App& app, CheckOptions& o) {
  CLI::App* check_cmd = app.add_subcommand("check", "Back-to-back check of an external controller trace");
  check_cmd->add_option("--spec", o.spec_path, "Spec file (JSON)")->required();
  check_cmd->add_option("--trace", o.trace_path, "Trace file (CSV; - reads standard input)")->required();
  check_cmd->add_option("--scalar", o.scalar, "Scalar of the traced controller")
      ->check(CLI::IsMember({"float", "double"}))
      ->capture_default_str();
  check_cmd->add_option("--report", o.report_path, "Write the report (JSON) to this file");
  check_cmd->add_option("--junit", o.junit_path, "Write the verdict as JUnit XML to this file");
  check_cmd->add_option("--threads", o.threads, "Worker threads (0: all hardware threads)")
      ->check(CLI::Range(0u, 1024u))
      ->capture_default_str();
  check_cmd->add_flag("--rigorous", o.rigorous,
                      "Also judge each row against the enclosure of the deployed law (proved verdicts)");
  return check_cmd;
}

CLI::Option* add_diff_command(CLI::App& app, DiffOptions& o) {
  // Numbers are taken as text and validated by run_diff (exit 2, one line): CLI11 would clamp
  // an out-of-range --cases to 2^64 - 1 and print the usage with the error.
  CLI::App* diff_cmd = app.add_subcommand("diff", "Differential campaign: production against reference");
  // The core names come from the bindings, whose construction designs every law at 50 digits:
  // they are filled in only when a help text is printed.
  CLI::Option* law_option = diff_cmd->add_option("--law", o.law, "all, or one law or core (default all)");
  diff_cmd->add_option("--cases", o.cases, "Generated cases per core, 1 to 10^12 (default 10000)");
  diff_cmd->add_option("--seed", o.seed, "Seed of the case generator (default 1)");
  diff_cmd->add_option("--shard", o.shard, "Shard I/N of the campaign (default 0/1)");
  diff_cmd->add_option("--out", o.out_path, "Summary file (JSON)");
  diff_cmd->add_option("--merge", o.merge, "Merge shard summaries instead of running");
  diff_cmd->add_flag("--allow-partial", o.allow_partial,
                     "With --merge: merge an incomplete shard set (marked partial, missing_shards listed)");
  diff_cmd->add_option("--threads", o.threads, "Worker threads, 0 to 1024 (default 0: all cores)");
  diff_cmd->add_flag("--rigorous", o.rigorous, "Also prove every one-step sample against the Arb enclosure of its law");
  diff_cmd->add_flag("--budgets", o.budgets, "With --rigorous: the budget campaign (exit 1 if an error exceeds its budget)");
  return law_option;
}

CLI::App* add_prove_command(CLI::App& app, ProveOptions& o) {
  CLI::App* prove_cmd = app.add_subcommand("prove", "Exact-rational certificate for a deployed design");
  auto* prove_spec = prove_cmd->add_option("SPEC", o.spec_path, "Spec file (JSON)");
  prove_cmd->add_option("--scalar", o.scalar, "Scalar of the deployed gains")
      ->check(CLI::IsMember({"float", "double"}))
      ->capture_default_str();
  prove_cmd->add_option("--recheck", o.recheck_path,
                        "Re-check a certificate (JSON) with the kernel from its own inputs")
      ->excludes(prove_spec);
  prove_cmd->add_option("--gains", o.gains_path,
                        "Prove the coefficients of this gains file (imsmc design --emit-gains format); "
                        "with --recheck, require the certificate to be of this file");
  return prove_cmd;
}

CLI::App* add_evidence_command(CLI::App& app, EvidenceOptions& o) {
  CLI::App* evidence_cmd = app.add_subcommand("evidence", "Build the evidence bundle");
  evidence_cmd->add_option("--out", o.out_dir,
                           "Output directory (a new one, or one imsmc wrote before; see --force)")
      ->capture_default_str();
  evidence_cmd->add_flag("--force", o.force, "Replace an existing --out directory that imsmc did not write");
  evidence_cmd->add_option("--verify", o.verify_dir,
                           "Re-hash an existing bundle against its manifest (exit 0 intact, 1 changed/missing/extra)");
  evidence_cmd->add_option("--seed", o.seed, "Campaign seed")
      ->check(integer_up_to(std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  evidence_cmd->add_option("--cases", o.cases, "Campaign size per core (0: the default, 200000)")
      ->check(integer_up_to(kMaxEvidenceCases));
  evidence_cmd->add_option("--junit", o.junit_path,
                           "JUnit XML of the test suite (scripts/test writes build/release/junit.xml): the result of "
                           "each requirement in traceability.json and the report (without it: not_run)")
      ->excludes("--verify");
  evidence_cmd->add_option("--coverage", o.coverage_dir,
                           "Output directory of scripts/coverage: its coverage.json joins the bundle, with a table "
                           "in the report")
      ->excludes("--verify");
  evidence_cmd->add_option("--pil", o.pil_dir,
                           "Output directory of scripts/pil: its pil-report.json joins the bundle, with a "
                           "target-in-the-loop table in the report (a failed run: exit 1)")
      ->excludes("--verify");
  return evidence_cmd;
}

// The core names come from the bindings, whose construction designs every law at 50 digits.
void describe_laws(CLI::Option* law_option) {
  law_option->description("all, or one law or core (default all). " + name_list("Laws and cores", diff_core_names()));
}

void add_commands(CLI::App& app, CommandLine& cl) {
  app.require_subcommand(1, 1);
  app.fallthrough(false);
  app.set_version_flag("--version", "imsmc " + tool_version());
  cl.design_cmd = add_design_command(app, cl.design);
  add_eval_command(app, cl.eval);
  add_simulate_command(app, cl.simulate);
  add_check_command(app, cl.check);
  cl.diff_law = add_diff_command(app, cl.diff);
  add_prove_command(app, cl.prove);
  cl.evidence_cmd = add_evidence_command(app, cl.evidence);
  app.add_subcommand("version", "Tool and library versions (JSON)");
  CLI::App* help_cmd =
      app.add_subcommand("help", "Help of imsmc or of one subcommand (imsmc help SUB = imsmc SUB --help)");
  help_cmd->add_option("SUBCOMMAND", cl.help_topic, "Subcommand");
}

// Parses the command line; returns an exit code when the run ends here (help, version, usage).
std::optional<int> parse(CLI::App& app, const CommandLine& cl, int argc, char** argv) {
  const auto known = app.get_subcommands([](const CLI::App*) { return true; });
  const bool known_name = argc > 1 && std::any_of(known.begin(), known.end(), [&](const CLI::App* s) {
                            return s->get_name() == argv[1];
                          });
  if (argc > 1 && argv[1][0] != '-' && !known_name) {
    return report_error(kExitInvalidInput, "usage", "", std::string("unknown subcommand \"") + argv[1] +
                                                            "\" (imsmc --help lists them)");
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    describe_laws(cl.diff_law);
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    describe_laws(cl.diff_law);
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Unknown subcommand or option, missing argument, out-of-range value: usage error, one
    // line naming the option (`imsmc SUB --help` shows the usage).
    const CLI::App* failing = &app;
    for (const CLI::App* sub : app.get_subcommands()) failing = sub;
    const std::string where = failing == &app ? "imsmc --help" : "imsmc " + failing->get_name() + " --help";
    return report_error(kExitInvalidInput, "usage", "", usage_message(e) + " (" + where + ")");
  }
  // An option given with an empty value is a mistake, not "no file".
  if (cl.evidence_cmd->get_option("--verify")->count() > 0 && cl.evidence.verify_dir.empty()) {
    return report_error(kExitInvalidInput, "usage", "--verify", "empty directory name");
  }
  if (cl.evidence_cmd->get_option("--junit")->count() > 0 && cl.evidence.junit_path.empty()) {
    return report_error(kExitInvalidInput, "usage", "--junit", "empty file name");
  }
  if (cl.evidence_cmd->get_option("--coverage")->count() > 0 && cl.evidence.coverage_dir.empty()) {
    return report_error(kExitInvalidInput, "usage", "--coverage", "empty directory name");
  }
  if (cl.evidence_cmd->get_option("--pil")->count() > 0 && cl.evidence.pil_dir.empty()) {
    return report_error(kExitInvalidInput, "usage", "--pil", "empty directory name");
  }
  const std::pair<const char*, const std::string*> emitted[] = {{"--emit-gains", &cl.design.emit_gains},
                                                                 {"--emit-header", &cl.design.emit_header}};
  for (const auto& [option, value] : emitted) {
    if (cl.design_cmd->get_option(option)->count() > 0 && value->empty()) {
      return report_error(kExitInvalidInput, "usage", option, "empty file name");
    }
  }
  return std::nullopt;
}

// Runs the parsed subcommand and maps its errors to the contract's exit codes.
int dispatch(const CLI::App& app, const CommandLine& cl) {
  try {
    const std::string name = app.get_subcommands().front()->get_name();
    if (name == "design") return run_design(cl.design);
    if (name == "eval") return run_eval(cl.eval);
    if (name == "simulate") return run_simulate(cl.simulate);
    if (name == "check") return run_check(cl.check);
    if (name == "diff") return run_diff(cl.diff);
    if (name == "prove") return run_prove(cl.prove);
    if (name == "evidence") {
      return cl.evidence.verify_dir.empty() ? run_evidence(cl.evidence) : run_evidence_verify(cl.evidence.verify_dir);
    }
    if (name == "version") return run_version();
    if (name == "help") {
      if (!cl.help_topic.empty() && cl.help_topic.front() == "diff") describe_laws(cl.diff_law);  // as diff --help
      return print_help(app, cl.help_topic);
    }
    return report_error(kExitInternal, "internal", "", "unhandled subcommand " + name);
  } catch (const imsmc::InputError& e) {
    return report_error(kExitInvalidInput, e.code(), e.field(), e.message());
  } catch (const std::exception& e) {
    return report_error(kExitInternal, "internal", "", std::string("internal error (please report): ") + e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  install_interrupt_cleanup();  // before any thread: workers inherit the blocked signals
  CLI::App app{"imsmc: reference oracle, production cores and proofs for sliding-mode control of "
               "induction motors.\nExit codes: 0 ok, 1 violation found, 2 invalid input or usage, "
               "3 internal error."};
  CommandLine cl;
  add_commands(app, cl);
  if (const std::optional<int> done = parse(app, cl, argc, argv)) return *done;
  return dispatch(app, cl);
}
