// The JUnit reader of `imsmc evidence --junit FILE`: a strict reader of the XML subset JUnit
// files use (elements, attributes, comments, CDATA, processing instructions, the five named
// entities and character references). The file comes from outside the tool, so everything else
// is refused naming FILE:LINE:COLUMN: a DOCTYPE (entity expansion), ill-formed UTF-8, control
// characters, unbalanced tags, nesting beyond kMaxJunitDepth, more than kMaxJunitTestCases cases.
#include <string_view>

#include "imsmc/oracle/evidence/traceability.hpp"
#include "imsmc/oracle/io/sha256.hpp"
#include "imsmc/oracle/io/text.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_name_start(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || c == ':'; }
bool is_name_char(char c) { return is_name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.'; }

void append_utf8(std::string& out, unsigned long cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// What the reader learns of one testcase element.
struct CaseState {
  bool failed = false;
  bool skipped = false;
};

class JunitParser {
 public:
  JunitParser(std::string_view text, std::string source) : text_(text), source_(std::move(source)) {}

  JunitResults parse() {
    check_characters();
    skip_misc(/*prolog=*/true);
    if (at_end()) fail("empty_junit", "no root element (expected <testsuites> or <testsuite>)");
    if (!starts_with("<") || pos_ + 1 >= text_.size() || !is_name_start(text_[pos_ + 1])) {
      fail("malformed_junit", "expected the root element <testsuites> or <testsuite>");
    }
    element("", 1, nullptr);
    skip_misc(/*prolog=*/false);
    if (!at_end()) fail("malformed_junit", "content after the root element");
    results_.sha256 = sha256_hex(text_);
    return std::move(results_);
  }

 private:
  [[noreturn]] void fail(const std::string& code, const std::string& message) const {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < pos_ && i < text_.size(); ++i) {
      if (text_[i] == '\n') ++line, column = 1;
      else ++column;
    }
    throw InputError(code, sanitize_text(source_, 300) + ":" + std::to_string(line) + ":" + std::to_string(column),
                     message);
  }

  bool at_end() const { return pos_ >= text_.size(); }
  bool starts_with(std::string_view s) const { return text_.substr(pos_, s.size()) == s; }
  void expect(std::string_view s, const std::string& what) {
    if (!starts_with(s)) fail("malformed_junit", "expected '" + std::string(s) + "' " + what);
    pos_ += s.size();
  }
  void skip_spaces() {
    while (!at_end() && is_space(text_[pos_])) ++pos_;
  }
  // Moves past `terminator`, or fails naming what was left open.
  void skip_past(std::string_view terminator, const std::string& what) {
    const std::size_t end = text_.find(terminator, pos_);
    if (end == std::string_view::npos) fail("malformed_junit", what + " is not closed");
    pos_ = end + terminator.size();
  }

  // Well-formed UTF-8 and no control characters but tab, line feed and carriage return.
  void check_characters() {
    if (const auto bad = first_invalid_utf8(text_)) {
      pos_ = *bad;
      fail("invalid_utf8", "ill-formed UTF-8 byte \\x" + hex_byte(static_cast<unsigned char>(text_[*bad])));
    }
    for (pos_ = 0; pos_ < text_.size(); ++pos_) {
      const auto c = static_cast<unsigned char>(text_[pos_]);
      if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') {
        fail("invalid_character", "control character \\x" + hex_byte(c) + " (not allowed in XML)");
      }
    }
    pos_ = 0;
  }

  // Whitespace, comments and processing instructions (and, in the prolog, the XML declaration).
  void skip_misc(bool prolog) {
    while (true) {
      skip_spaces();
      if (starts_with("<!--")) {
        skip_past("-->", "a comment");
      } else if (starts_with("<?")) {
        skip_past("?>", "a processing instruction");
      } else if (starts_with("<!DOCTYPE") || starts_with("<!")) {
        fail("unsupported_xml", prolog ? "a DOCTYPE is not accepted in a JUnit file (entities could expand)"
                                       : "a markup declaration is not accepted after the root element");
      } else {
        return;
      }
    }
  }

  std::string name() {
    const std::size_t start = pos_;
    if (at_end() || !is_name_start(text_[pos_])) fail("malformed_junit", "expected an element or attribute name");
    while (!at_end() && is_name_char(text_[pos_])) ++pos_;
    return std::string(text_.substr(start, pos_ - start));
  }

  // An entity or character reference at pos_ ('&'), appended decoded to `out`.
  void reference(std::string& out) {
    const std::size_t semicolon = text_.find(';', pos_);
    if (semicolon == std::string_view::npos || semicolon - pos_ > 12) fail("bad_entity", "'&' starts no entity");
    const std::string_view ref = text_.substr(pos_ + 1, semicolon - pos_ - 1);
    if (ref == "lt") out += '<';
    else if (ref == "gt") out += '>';
    else if (ref == "amp") out += '&';
    else if (ref == "quot") out += '"';
    else if (ref == "apos") out += '\'';
    else if (ref.size() >= 2 && ref[0] == '#') out += character_reference(ref);
    else fail("bad_entity", "unknown entity &" + sanitize_text(ref, 20) + "; (only lt, gt, amp, quot, apos)");
    pos_ = semicolon + 1;
  }

  std::string character_reference(std::string_view ref) {
    const bool hex = ref[1] == 'x';
    const std::string_view digits = ref.substr(hex ? 2 : 1);
    unsigned long cp = 0;
    for (char c : digits) {
      const int d = (c >= '0' && c <= '9') ? c - '0'
                    : hex && c >= 'a' && c <= 'f' ? c - 'a' + 10
                    : hex && c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
      if (d < 0 || cp > 0x10FFFF) fail("bad_entity", "malformed character reference &" + sanitize_text(ref, 20) + ";");
      cp = cp * (hex ? 16 : 10) + static_cast<unsigned long>(d);
    }
    const bool allowed = cp == 0x9 || cp == 0xA || cp == 0xD || (cp >= 0x20 && cp <= 0xD7FF) ||
                         (cp >= 0xE000 && cp <= 0xFFFD) || (cp >= 0x10000 && cp <= 0x10FFFF);
    if (digits.empty() || !allowed) fail("bad_entity", "character reference &" + sanitize_text(ref, 20) + "; is not an XML character");
    std::string out;
    append_utf8(out, cp);
    return out;
  }

  std::map<std::string, std::string> attributes(const std::string& element_name) {
    std::map<std::string, std::string> attrs;
    while (true) {
      const bool spaced = !at_end() && is_space(text_[pos_]);
      skip_spaces();
      if (at_end()) fail("malformed_junit", "<" + element_name + "> is not closed");
      if (text_[pos_] == '>' || starts_with("/>")) return attrs;
      if (!spaced) fail("malformed_junit", "expected a space before the attribute");
      const std::size_t at = pos_;
      const std::string key = name();
      skip_spaces();
      expect("=", "after the attribute " + key);
      skip_spaces();
      if (at_end() || (text_[pos_] != '"' && text_[pos_] != '\'')) fail("malformed_junit", "expected a quoted value");
      const char quote = text_[pos_++];
      std::string value;
      while (!at_end() && text_[pos_] != quote) {
        if (text_[pos_] == '<') fail("malformed_junit", "'<' inside an attribute value");
        if (text_[pos_] == '&') reference(value);
        else value += text_[pos_++];
      }
      if (at_end()) fail("malformed_junit", "the value of " + key + " is not closed");
      ++pos_;
      if (!attrs.emplace(key, std::move(value)).second) {
        pos_ = at;
        fail("duplicate_attribute", "attribute " + key + " given twice");
      }
    }
  }

  // The element at pos_ ('<' then a name), its content and its end tag.
  void element(const std::string& parent, std::size_t depth, CaseState* enclosing_case) {
    if (depth > kMaxJunitDepth) fail("too_deep", "elements nested deeper than " + std::to_string(kMaxJunitDepth));
    const std::size_t start = pos_;
    ++pos_;
    const std::string tag = name();
    const auto attrs = attributes(tag);
    check_placement(tag, parent, start);
    if (enclosing_case != nullptr) {
      if (tag == "failure" || tag == "error") enclosing_case->failed = true;
      if (tag == "skipped") enclosing_case->skipped = true;
    }
    CaseState this_case;
    CaseState* case_state = tag == "testcase" ? &this_case : nullptr;
    if (starts_with("/>")) {
      pos_ += 2;
    } else {
      ++pos_;  // '>'
      content(tag, depth, case_state != nullptr ? case_state : enclosing_case);
    }
    if (case_state != nullptr) record_case(attrs, this_case, start);
  }

  void check_placement(const std::string& tag, const std::string& parent, std::size_t start) {
    const bool root = parent.empty();
    if (root && tag != "testsuites" && tag != "testsuite") {
      pos_ = start;
      fail("not_junit", "the root element is <" + sanitize_text(tag, 40) + ">, expected <testsuites> or <testsuite>");
    }
    if (tag == "testcase" && parent != "testsuite") {
      pos_ = start;
      fail("malformed_junit", "<testcase> outside a <testsuite>");
    }
  }

  void content(const std::string& tag, std::size_t depth, CaseState* case_state) {
    std::string ignored_text;
    while (true) {
      const std::size_t lt = text_.find_first_of("<&", pos_);
      if (lt == std::string_view::npos) fail("malformed_junit", "<" + tag + "> is not closed");
      pos_ = lt;
      if (text_[pos_] == '&') {
        reference(ignored_text);
        ignored_text.clear();
      } else if (starts_with("</")) {
        pos_ += 2;
        const std::string closing = name();
        if (closing != tag) fail("malformed_junit", "</" + sanitize_text(closing, 40) + "> closes <" + tag + ">");
        skip_spaces();
        expect(">", "to end </" + tag + ">");
        return;
      } else if (starts_with("<!--")) {
        skip_past("-->", "a comment");
      } else if (starts_with("<![CDATA[")) {
        skip_past("]]>", "a CDATA section");
      } else if (starts_with("<?")) {
        skip_past("?>", "a processing instruction");
      } else if (starts_with("<!")) {
        fail("unsupported_xml", "a markup declaration inside <" + tag + ">");
      } else {
        element(tag, depth + 1, case_state);
      }
    }
  }

  void record_case(const std::map<std::string, std::string>& attrs, const CaseState& state, std::size_t start) {
    const auto name_it = attrs.find("name");
    if (name_it == attrs.end() || name_it->second.empty()) {
      pos_ = start;
      fail("missing_attribute", "<testcase> without a name");
    }
    const auto status_it = attrs.find("status");
    const std::string status = status_it == attrs.end() ? "" : status_it->second;
    const TestOutcome outcome = state.failed || status == "fail"                                        ? TestOutcome::kFailed
                                : state.skipped || status == "notrun" || status == "disabled" ? TestOutcome::kNotRun
                                                                                                : TestOutcome::kPassed;
    if (results_.outcomes.size() >= kMaxJunitTestCases) {
      pos_ = start;
      fail("too_many_tests", "more than " + std::to_string(kMaxJunitTestCases) + " test cases");
    }
    if (!results_.outcomes.emplace(name_it->second, outcome).second) {
      pos_ = start;
      fail("duplicate_test", "test case " + sanitize_text(name_it->second, 200) + " is listed twice");
    }
  }

  std::string_view text_;
  std::string source_;
  std::size_t pos_ = 0;
  JunitResults results_;
};

}  // namespace

JunitResults parse_junit(const std::string& text, const std::string& source) {
  return JunitParser(text, source).parse();
}

JunitResults read_junit_file(const std::string& path) {
  return parse_junit(read_input_file(path, kMaxJunitBytes), path);
}

}  // namespace imsmc::oracle
