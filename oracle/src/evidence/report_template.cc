// The report template's placeholders and its Markdown subset (report_template.hpp): headings,
// paragraphs, "- " lists with indented continuation lines, `code`, **bold** and [text](href).
#include "report_template.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "evidence_report.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/reference/numeric_io.hpp"

namespace imsmc::oracle::evidence {
namespace {

const char* const kTocMarker = "\x01toc\x01";

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

std::string format_number(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

// A JSON value for the prose: integers as they are, other numbers (and exact decimal strings)
// with `digits` significant digits.
std::string format_value(const Json& v, int digits) {
  if (v.is_number_integer()) return v.dump();
  if (v.is_number_float()) return format_number(v.get<double>(), digits);
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (const auto q = reference::parse_exact(s)) return format_number(reference::from_rational<double>(*q), digits);
    return s;
  }
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_null()) return "n/a";
  return v.dump();
}

// Fills the inline placeholders of one template's lines, reading each bundle file once.
class Filler {
 public:
  explicit Filler(const ReportInputs& in) : in_(in) {}

  std::string fill(const std::string& line) {
    std::string out;
    std::size_t at = 0;
    for (std::size_t open = line.find("{{"); open != std::string::npos; open = line.find("{{", at)) {
      const std::size_t close = line.find("}}", open);
      if (close == std::string::npos) throw std::logic_error("report template: unclosed {{ in: " + line);
      out += line.substr(at, open - at) + value(line.substr(open + 2, close - open - 2));
      at = close + 2;
    }
    return out + line.substr(at);
  }

 private:
  std::string value(std::string key) {
    int digits = 4;
    if (const auto bar = key.rfind('|'); bar != std::string::npos) {
      digits = std::stoi(key.substr(bar + 1));
      key = key.substr(0, bar);
    }
    const auto hash = key.find('#');
    if (hash == std::string::npos) {
      const auto it = in_.values.find(key);
      if (it == in_.values.end()) throw std::logic_error("report template: no value named {{" + key + "}}");
      return it->second;
    }
    const Json& doc = file(key.substr(0, hash));
    const Json::json_pointer pointer(key.substr(hash + 1));
    if (!doc.contains(pointer)) throw std::logic_error("report template: {{" + key + "}} is not in the bundle");
    return format_value(doc.at(pointer), digits);
  }

  const Json& file(const std::string& rel) {
    auto it = files_.find(rel);
    if (it != files_.end()) return it->second;
    std::ifstream f(in_.bundle_root / rel, std::ios::binary);
    if (!f) throw std::logic_error("report template: the bundle has no file " + rel);
    std::ostringstream text;
    text << f.rdbuf();
    return files_.emplace(rel, Json::parse(text.str())).first->second;
  }

  const ReportInputs& in_;
  std::map<std::string, Json> files_;
};

struct Line {
  std::string text;
  const Block* block = nullptr;
  bool toc = false;
};

std::vector<Line> expand(const std::string& report_template, const ReportInputs& in) {
  Filler filler(in);
  std::vector<Line> out;
  std::istringstream lines(report_template);
  bool in_comment = false;
  for (std::string line; std::getline(lines, line);) {
    const std::string t = trim(line);
    if (in_comment || starts_with(t, "<!--")) {
      in_comment = t.find("-->") == std::string::npos;
      continue;
    }
    if (t == "{{toc}}") {
      out.push_back({"", nullptr, true});
    } else if (starts_with(t, "{{block:") && t.size() > 10 && t.compare(t.size() - 2, 2, "}}") == 0) {
      const std::string name = t.substr(8, t.size() - 10);
      const auto it = in.blocks.find(name);
      if (it == in.blocks.end()) throw std::logic_error("report template: no block named " + name);
      out.push_back({"", &it->second, false});
    } else {
      out.push_back({filler.fill(line)});
    }
  }
  return out;
}

// Anchors made unique as GitHub makes them: the second "x" is "x-1".
class Anchors {
 public:
  std::string unique(const std::string& title) {
    const std::string base = slug(title);
    const int n = seen_[base]++;
    return n == 0 ? base : base + "-" + std::to_string(n);
  }

 private:
  std::map<std::string, int> seen_;
};

// Inline markup of already escaped text.
std::string inline_escaped(const std::string& t) {
  std::string out;
  for (std::size_t i = 0; i < t.size();) {
    if (t[i] == '`') {
      if (const auto e = t.find('`', i + 1); e != std::string::npos) {
        out += "<code>" + t.substr(i + 1, e - i - 1) + "</code>";
        i = e + 1;
        continue;
      }
    }
    if (t.compare(i, 2, "**") == 0) {
      if (const auto e = t.find("**", i + 2); e != std::string::npos) {
        out += "<strong>" + inline_escaped(t.substr(i + 2, e - i - 2)) + "</strong>";
        i = e + 2;
        continue;
      }
    }
    if (t[i] == '[') {
      const auto mid = t.find("](", i);
      const auto end = mid == std::string::npos ? mid : t.find(')', mid);
      if (end != std::string::npos && t.find(']', i) == mid) {
        std::string href = t.substr(mid + 2, end - mid - 2);
        for (auto q = href.find('"'); q != std::string::npos; q = href.find('"', q)) href.replace(q, 1, "&quot;");
        out += "<a href=\"" + href + "\">" + inline_escaped(t.substr(i + 1, mid - i - 1)) + "</a>";
        i = end + 1;
        continue;
      }
    }
    out += t[i++];
  }
  return out;
}

std::string strip_tags(const std::string& html) {
  std::string out;
  bool in_tag = false;
  for (const char c : html) {
    if (c == '<') in_tag = true;
    else if (c == '>') in_tag = false;
    else if (!in_tag) out += c;
  }
  return out;
}

// Gives every <h2> and <h3> an id and puts the table of contents at its marker.
std::string with_heading_ids(std::string html) {
  Anchors anchors;
  std::string toc = "<nav class=\"toc\" id=\"contents\"><p class=\"toc-title\">Contents</p>\n<ol>\n";
  bool sub_open = false, item_open = false;
  for (std::size_t at = html.find("<h"); at != std::string::npos; at = html.find("<h", at + 1)) {
    if (html.compare(at, 4, "<h2>") != 0 && html.compare(at, 4, "<h3>") != 0) continue;
    const char level = html[at + 2];
    const std::size_t end = html.find(std::string("</h") + level + ">", at);
    if (end == std::string::npos) break;
    const std::string inner = html.substr(at + 4, end - at - 4);
    const std::string id = anchors.unique(strip_tags(inner));
    html.insert(at + 3, " id=\"" + id + "\"");
    const std::string link = "<a href=\"#" + id + "\">" + strip_tags(inner) + "</a>";
    if (level == '2') {
      if (sub_open) toc += "</ol>";
      if (item_open) toc += "</li>\n";
      toc += "<li>" + link;
      sub_open = false;
      item_open = true;
    } else {
      if (!sub_open) toc += "<ol>";
      toc += "<li>" + link + "</li>";
      sub_open = true;
    }
  }
  if (sub_open) toc += "</ol>";
  if (item_open) toc += "</li>\n";
  toc += "</ol></nav>\n";
  const auto marker = html.find(kTocMarker);
  if (marker != std::string::npos) html.replace(marker, std::char_traits<char>::length(kTocMarker), toc);
  return html;
}

}  // namespace

std::string slug(const std::string& text) {
  std::string s;
  for (const unsigned char c : text) {
    if (c < 128 && std::isalnum(c)) s += static_cast<char>(std::tolower(c));
    else if (c == ' ' || c == '-') s += '-';
    else if (c == '_') s += '_';
  }
  return s;
}

std::string inline_html(const std::string& text) { return inline_escaped(html_escape(text)); }

std::string render_markdown(const std::string& report_template, const ReportInputs& in) {
  std::string body;
  for (const Line& line : expand(report_template, in)) {
    if (line.block) body += line.block->markdown;
    else if (line.toc) body += std::string(kTocMarker) + "\n";
    else body += line.text + "\n";
  }
  Anchors anchors;
  std::string toc;
  std::istringstream lines(body);
  for (std::string line; std::getline(lines, line);) {
    for (const char* prefix : {"## ", "### "}) {
      if (!starts_with(line, prefix)) continue;
      const std::string title = line.substr(std::char_traits<char>::length(prefix));
      toc += std::string(prefix[2] == '#' ? "  " : "") + "- [" + title + "](#" + anchors.unique(title) + ")\n";
    }
  }
  const auto marker = body.find(kTocMarker);
  if (marker != std::string::npos) body.replace(marker, std::char_traits<char>::length(kTocMarker) + 1, toc);
  return body;
}

std::string render_html_body(const std::string& report_template, const ReportInputs& in) {
  std::string html;
  std::vector<std::string> paragraph, items;
  const auto flush = [&] {
    if (!paragraph.empty()) {
      std::string text;
      for (const std::string& p : paragraph) text += (text.empty() ? "" : " ") + p;
      html += "<p>" + inline_html(text) + "</p>\n";
      paragraph.clear();
    }
    if (!items.empty()) {
      html += "<ul>\n";
      for (const std::string& i : items) html += "<li>" + inline_html(i) + "</li>\n";
      html += "</ul>\n";
      items.clear();
    }
  };
  for (const Line& line : expand(report_template, in)) {
    const std::string t = trim(line.text);
    if (line.block || line.toc) {
      flush();
      html += line.block ? line.block->html : std::string(kTocMarker);
    } else if (t.empty()) {
      flush();
    } else if (t[0] == '#') {
      flush();
      const std::size_t level = std::min<std::size_t>(t.find_first_not_of('#'), 6);
      const std::string tag = "h" + std::to_string(level);
      html += "<" + tag + ">" + inline_html(trim(t.substr(level))) + "</" + tag + ">\n";
    } else if (starts_with(t, "- ") && line.text[0] == '-') {
      if (!paragraph.empty()) flush();
      items.push_back(t.substr(2));
    } else if (!items.empty() && line.text[0] == ' ') {
      items.back() += " " + t;
    } else {
      if (!items.empty()) flush();
      paragraph.push_back(t);
    }
  }
  flush();
  return with_heading_ids(html);
}

}  // namespace imsmc::oracle::evidence
