// Fuzz target `eval_line`: one request line of `imsmc eval`. evaluate_line never throws; its
// answer must dump as JSON (the CLI prints it), and an "internal" error code means an exception
// other than InputError escaped an op.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_contract.hpp"
#include "imsmc/oracle/cli/commands.hpp"
#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::fuzz::eval_line_target {

namespace {

constexpr const char* kTarget = "eval_line";

}  // namespace

IMSMC_FUZZ_TARGET(kTarget) {
  const std::string line = imsmc::fuzz::text_input_at_default_digits(data, size);
  imsmc::oracle::Json answer;
  try {
    answer = imsmc::oracle::evaluate_line(line);
  } catch (const std::exception& e) {
    imsmc::fuzz::report_finding(kTarget, std::string("evaluate_line threw: ") + e.what());
  }
  imsmc::fuzz::require_dumpable(kTarget, answer, "the eval answer");
  const auto error = answer.find("error");
  if (error != answer.end() && error->is_object() && error->value("code", "") == "internal") {
    std::string message = "internal error: ";
    const auto text = error->find("message");
    if (text != error->end() && text->is_string()) message += text->get<std::string>();
    imsmc::fuzz::report_finding(kTarget, message);
  }
  return 0;
}

}  // namespace imsmc::fuzz::eval_line_target
