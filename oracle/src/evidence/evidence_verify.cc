// `imsmc evidence --verify DIR`: re-hashes a bundle against its manifest. Exit 0 when every
// listed file is present with its SHA-256 and size and nothing else is in the bundle (apart from
// manifest.json itself), 1 when a file changed, is missing or is extra, 2 when DIR holds no
// readable manifest.
#include "imsmc/oracle/evidence/evidence_verify.hpp"

#include <filesystem>
#include <iostream>
#include <set>

#include "imsmc/oracle/io/contract.hpp"
#include "imsmc/oracle/io/sha256.hpp"
#include "imsmc/oracle/io/text.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {
namespace fs = std::filesystem;

namespace {

// A manifest path must stay inside the bundle: relative, no "..", no empty component.
bool inside_bundle(const std::string& rel) {
  const fs::path p(rel);
  if (rel.empty() || p.is_absolute()) return false;
  for (const fs::path& part : p) {
    if (part == ".." || part.empty()) return false;
  }
  return true;
}

}  // namespace

int run_evidence_verify(const std::string& dir) {
  const fs::path root(dir);
  const Json manifest = read_json_file((root / "manifest.json").string());
  const Json* files = optional(manifest, "files", "manifest.json");
  if (files == nullptr || !files->is_array()) {
    throw InputError("wrong_type", "manifest.json: files", "the manifest has no files array");
  }
  Json changed = Json::array(), missing = Json::array(), extra = Json::array();
  std::set<std::string> listed;
  for (std::size_t i = 0; i < files->size(); ++i) {
    const Json& entry = (*files)[i];
    const std::string at = "manifest.json: files[" + std::to_string(i) + "]";
    const std::string& rel = require_string(entry, "path", at);
    const std::string& hash = require_string(entry, "sha256", at);
    if (!inside_bundle(rel)) throw InputError("invalid_value", at + ".path", "a path outside the bundle: " + sanitize_text(rel, 200));
    listed.insert(rel);
    std::error_code ec;
    if (!fs::is_regular_file(fs::symlink_status(root / rel, ec))) {
      missing.push_back(rel);
    } else if (sha256_file((root / rel).string()) != hash) {
      changed.push_back(rel);
    }
  }
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_directory()) continue;
    const std::string rel = fs::relative(it->path(), root).string();
    if (rel != "manifest.json" && listed.count(rel) == 0) extra.push_back(rel);
  }
  const bool intact = changed.empty() && missing.empty() && extra.empty();
  const Json report{{"bundle", dir},       {"files", listed.size()}, {"intact", intact},
                    {"changed", changed},  {"missing", missing},     {"extra", extra}};
  std::cout << report.dump(2, ' ', false, Json::error_handler_t::replace) << std::endl;
  std::cerr << "imsmc evidence --verify: " << sanitize_text(dir, 300)
            << (intact ? ": intact (" + std::to_string(listed.size()) + " files match the manifest)"
                       : ": NOT intact (" + std::to_string(changed.size()) + " changed, " +
                             std::to_string(missing.size()) + " missing, " + std::to_string(extra.size()) + " extra)")
            << std::endl;
  return intact ? kExitOk : kExitViolation;
}

}  // namespace imsmc::oracle
