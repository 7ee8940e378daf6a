// One check of a refused input file, shared by the evidence-section tests: the loader throws
// InputError with the expected code, naming the field (when one is given) and the file.
#ifndef IMSMC_TESTS_SUPPORT_INPUT_ERRORS_HPP
#define IMSMC_TESTS_SUPPORT_INPUT_ERRORS_HPP

#include <gtest/gtest.h>

#include <string>

#include "imsmc/reference/errors.hpp"

namespace imsmc::test {

/// A bad input: its text, the InputError code it must raise and the field the error must name
/// ("" when any field will do).
struct BadInput {
  std::string text, code, field;
};

/// Expects load() to throw InputError with b.code, naming b.field (when not empty) and, in its
/// message, the file `path`.
template <typename Load>
void expect_input_error(Load load, const BadInput& b, const std::string& path) {
  try {
    load();
    ADD_FAILURE() << "accepted: " << b.text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.code(), b.code) << b.text << ": " << e.what();
    if (!b.field.empty()) {
      EXPECT_EQ(e.field(), b.field) << b.text << ": " << e.what();
    }
    EXPECT_NE(e.message().find(path), std::string::npos) << "the message names the file: " << e.what();
  }
}

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_SUPPORT_INPUT_ERRORS_HPP
