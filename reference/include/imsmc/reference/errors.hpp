// Errors of the reference layer. User-input errors throw InputError naming the offending field;
// the CLI maps InputError to exit code 2 and anything else to exit code 3.
#ifndef IMSMC_REFERENCE_ERRORS_HPP
#define IMSMC_REFERENCE_ERRORS_HPP

#include <stdexcept>
#include <string>

namespace imsmc {

/// Invalid user input: `code` is a stable machine-readable reason (e.g. "out_of_range",
/// "not_a_number", "not_positive_definite"), `field` a JSON path ("spec.Q", "x[1]").
class InputError : public std::invalid_argument {
 public:
  InputError(std::string code, std::string field, const std::string& message)
      : std::invalid_argument(field.empty() ? message : field + ": " + message),
        code_(std::move(code)),
        field_(std::move(field)),
        message_(message) {}
  const std::string& code() const noexcept { return code_; }
  const std::string& field() const noexcept { return field_; }
  /// The reason without the field prefix.
  const std::string& message() const noexcept { return message_; }

 private:
  std::string code_;
  std::string field_;
  std::string message_;
};

/// A numerical method failed on valid input (no convergence, breakdown). Maps to exit code 3
/// unless a caller can attribute it to an input property and rethrows an InputError.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace imsmc

#endif  // IMSMC_REFERENCE_ERRORS_HPP
