// Text that crosses the tool's boundary: UTF-8 validation of inputs and safe rendering of user
// text inside messages (error objects, stderr lines, reports).
#ifndef IMSMC_ORACLE_TEXT_HPP
#define IMSMC_ORACLE_TEXT_HPP

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace imsmc::oracle {

/// Length (1-4) of the well-formed UTF-8 sequence starting at text[i] (i < text.size()), or 0
/// when it is ill-formed (the byte ranges of RFC 3629, table 3-7 of the Unicode standard).
std::size_t utf8_sequence_length(std::string_view text, std::size_t i);

/// Offset of the first byte that does not belong to a well-formed UTF-8 sequence (RFC 3629:
/// no overlong forms, no surrogates, nothing above U+10FFFF), or nullopt for valid text.
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

/// `text` made safe for a one-line message and for JSON output: valid UTF-8 is kept, every
/// byte of an ill-formed sequence becomes "\xHH", control characters become "\n", "\t",
/// "\r" or "\u00HH"; the result is cut to `max_bytes` (then "..." is appended).
std::string sanitize_text(std::string_view text, std::size_t max_bytes = 4096);

/// Two lower-case hex digits.
std::string hex_byte(unsigned char byte);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_TEXT_HPP
