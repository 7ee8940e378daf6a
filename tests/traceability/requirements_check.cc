#include "requirements_check.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace imsmc::test {
namespace fs = std::filesystem;
using oracle::Json;

namespace {

const char* const kLayers[] = {"reference", "production", "proofs", "oracle"};

std::vector<std::string> split_qualified(const std::string& name) {
  std::vector<std::string> parts;
  std::size_t at = 0;
  while (true) {
    const std::size_t next = name.find("::", at);
    parts.push_back(name.substr(at, next == std::string::npos ? std::string::npos : next - at));
    if (next == std::string::npos) return parts;
    at = next + 2;
  }
}

bool is_identifier(const std::string& s) {
  static const std::regex identifier("[A-Za-z_][A-Za-z0-9_]*");
  return std::regex_match(s, identifier);
}

bool file_opens(const SourceFile& file, const std::string& ns) {
  const std::regex opening("^\\s*namespace\\s+" + ns + "\\s*\\{");
  return std::any_of(file.lines.begin(), file.lines.end(),
                     [&](const std::string& line) { return std::regex_search(line, opening); });
}

// A declaration of `name` on one line (see symbol_declared).
bool line_declares(const std::string& line, const std::string& name) {
  if (line.find(name) == std::string::npos) return false;
  const std::string n = "\\b" + name + "\\b";
  const std::regex type("\\b(struct|class|union|enum(\\s+class|\\s+struct)?)\\s+" + n);
  const std::regex alias("\\busing\\s+" + n + "\\s*=");
  // A return type (or a constructor's owner) then the name and "(": no "=", "(" or "<<" before.
  const std::regex function("^\\s*(template\\s*<[^;]*>\\s*)?[A-Za-z_]([\\w:<>,*& ]*[\\w>&*])?\\s+[&*]*" + n + "\\s*\\(");
  const std::regex variable("^\\s*((inline|static|constexpr|const|extern)\\s+)+[\\w:<>,*& ]*[\\w>&*]\\s+[&*]*" + n +
                            "\\s*(=|;|\\{|\\[)");
  static const std::regex statement("^\\s*(return|else|new|delete|throw|case|goto|co_return|co_yield)\\b");
  if (std::regex_search(line, type) || std::regex_search(line, alias) || std::regex_search(line, variable)) return true;
  return std::regex_search(line, function) && !std::regex_search(line, statement);
}

bool file_declares(const SourceFile& file, const std::string& name) {
  return std::any_of(file.lines.begin(), file.lines.end(),
                     [&](const std::string& line) { return line_declares(line, name); });
}

const Json* member(const Json& j, const char* key) {
  const auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

// The string array `key` of requirement `r`, or a problem.
std::vector<std::string> string_list(const Json& r, const char* key, const std::string& id,
                                     std::vector<std::string>& problems) {
  std::vector<std::string> out;
  const Json* list = member(r, key);
  if (list == nullptr || !list->is_array()) {
    problems.push_back(id + ": \"" + key + "\" must be an array of strings");
    return out;
  }
  for (const Json& item : *list) {
    if (!item.is_string() || item.get<std::string>().empty()) {
      problems.push_back(id + ": \"" + key + "\" holds a non-string or empty entry");
      continue;
    }
    out.push_back(item.get<std::string>());
  }
  return out;
}

void check_tests(const std::vector<std::string>& tests, const LinkTargets& targets, const std::string& id,
                 std::vector<std::string>& problems) {
  if (tests.empty()) problems.push_back(id + ": no test");
  for (const std::string& t : tests) {
    if (targets.tests.count(t) != 0) continue;
    std::string hint;
    if (!targets.unbuilt_test_targets.empty()) {
      hint = " (test programs not built, so their tests are unknown: ";
      for (const std::string& u : targets.unbuilt_test_targets) hint += u + " ";
      hint.back() = ')';
    }
    problems.push_back(id + ": test \"" + t + "\" is not a CTest test" + hint);
  }
}

void check_one(const Json& r, const LinkTargets& targets, const std::vector<SourceFile>& sources,
               std::set<std::string>& ids, std::string& cited, std::vector<std::string>& problems) {
  static const std::regex id_form("REQ-(P1|P2|TOOL)-[A-Z0-9]+(-[A-Z0-9]+)*");
  const Json* id_json = member(r, "id");
  const std::string id = id_json != nullptr && id_json->is_string() ? id_json->get<std::string>() : "(no id)";
  if (!std::regex_match(id, id_form)) problems.push_back(id + ": the id is not REQ-P1-..., REQ-P2-... or REQ-TOOL-...");
  if (!ids.insert(id).second) problems.push_back(id + ": the id is used twice");
  for (const char* key : {"source", "text"}) {
    const Json* v = member(r, key);
    if (v == nullptr || !v->is_string() || v->get<std::string>().empty()) {
      problems.push_back(id + ": \"" + key + "\" must be a non-empty string");
    } else if (std::string(key) == "source") {
      cited += v->get<std::string>() + "\n";
    }
  }
  check_tests(string_list(r, "tests", id, problems), targets, id, problems);
  for (const char* key : {"reference", "production"}) {
    for (const std::string& s : string_list(r, key, id, problems)) {
      if (!symbol_declared(sources, s)) problems.push_back(id + ": " + key + " symbol \"" + s + "\" is not declared");
    }
  }
  for (const std::string& o : string_list(r, "obligations", id, problems)) {
    if (targets.obligations.count(o) == 0) problems.push_back(id + ": obligation \"" + o + "\" is in no certificate");
  }
  for (const std::string& c : string_list(r, "campaign_cores", id, problems)) {
    if (targets.cores.count(c) == 0) problems.push_back(id + ": campaign core \"" + c + "\" is not an imsmc diff core");
  }
}

}  // namespace

std::vector<SourceFile> load_sources(const std::string& repo) {
  std::vector<SourceFile> files;
  for (const char* layer : kLayers) {
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(repo) / layer)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".hpp" && ext != ".h" && ext != ".cc")) continue;
      SourceFile file{fs::relative(entry.path(), repo).string(), {}};
      std::ifstream in(entry.path());
      for (std::string line; std::getline(in, line);) {
        file.lines.push_back(line.substr(0, line.find("//")));
      }
      files.push_back(std::move(file));
    }
  }
  std::sort(files.begin(), files.end(), [](const SourceFile& a, const SourceFile& b) { return a.path < b.path; });
  return files;
}

bool symbol_declared(const std::vector<SourceFile>& sources, const std::string& qualified_name) {
  const std::vector<std::string> parts = split_qualified(qualified_name);
  if (parts.size() < 2 || parts[0] != "imsmc") return false;
  if (!std::all_of(parts.begin(), parts.end(), is_identifier)) return false;
  std::size_t at = 1;
  std::string layer;
  if (std::find(std::begin(kLayers), std::end(kLayers), parts[at]) != std::end(kLayers)) layer = parts[at++];
  const bool internal = at < parts.size() && parts[at] == "internal";
  if (internal) ++at;
  // One entity, optionally one member of it.
  if (at >= parts.size() || parts.size() - at > 2) return false;
  const std::string ns = layer.empty() ? "imsmc" : "imsmc::" + layer;
  for (const SourceFile& file : sources) {
    if (!layer.empty() && file.path.rfind(layer + "/", 0) != 0) continue;
    if (!file_opens(file, ns) || (internal && !file_opens(file, "internal"))) continue;
    if (!file_declares(file, parts[at])) continue;
    if (parts.size() - at == 1 || file_declares(file, parts[at + 1])) return true;
  }
  return false;
}

void add_ctest_names(const Json& ctest_json, LinkTargets& targets) {
  static const std::regex not_built("(.*)_NOT_BUILT");
  for (const Json& t : ctest_json.at("tests")) {
    const std::string name = t.at("name").get<std::string>();
    std::smatch m;
    if (std::regex_match(name, m, not_built)) targets.unbuilt_test_targets.insert(m[1]);
    else targets.tests.insert(name);
  }
}

std::set<std::string> equation_heading_tags(const std::string& equations_md) {
  static const std::regex heading("^#{2,3} (\\[[^\\]]+\\])");
  std::set<std::string> tags;
  std::istringstream in(equations_md);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, heading)) tags.insert(m[1]);
  }
  return tags;
}

std::vector<std::string> check_requirements(const Json& document, const LinkTargets& targets,
                                            const std::vector<SourceFile>& sources) {
  std::vector<std::string> problems;
  const Json* list = member(document, "requirements");
  if (list == nullptr || !list->is_array() || list->empty()) return {"\"requirements\" must be a non-empty array"};
  std::set<std::string> ids;
  std::string cited;  // every source text, to find the tags no requirement cites
  for (const Json& r : *list) {
    if (!r.is_object()) {
      problems.push_back("a requirement is not an object");
      continue;
    }
    check_one(r, targets, sources, ids, cited, problems);
  }
  // Every equation heading is cited by a requirement, or listed in not_covered with its reason.
  const Json* not_covered = member(document, "not_covered");
  for (const std::string& tag : targets.equation_tags) {
    if (cited.find(tag) != std::string::npos) continue;  // the tag's "]" keeps [P1 errata 1] from [P1 errata 10]
    const bool excused = not_covered != nullptr && not_covered->is_array() &&
                         std::any_of(not_covered->begin(), not_covered->end(), [&](const Json& e) {
                           return e.is_object() && e.value("tag", std::string()) == tag &&
                                  !e.value("reason", std::string()).empty();
                         });
    if (!excused) problems.push_back("equation tag " + tag + " is cited by no requirement and not listed in not_covered");
  }
  return problems;
}

}  // namespace imsmc::test
