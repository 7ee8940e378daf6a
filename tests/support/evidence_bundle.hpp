// One check of an evidence bundle, shared by the evidence-section tests: a file the bundle
// carries is there unchanged and listed in manifest.json with its SHA-256.
#ifndef IMSMC_TESTS_SUPPORT_EVIDENCE_BUNDLE_HPP
#define IMSMC_TESTS_SUPPORT_EVIDENCE_BUNDLE_HPP

#include <gtest/gtest.h>

#include <string>

#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/io/sha256.hpp"
#include "support/run_command.hpp"

namespace imsmc::test {

/// Expects BUNDLE/name to hold exactly `text` and BUNDLE/manifest.json to list it with the
/// SHA-256 of the bundled file.
inline void expect_bundled(const std::string& bundle, const std::string& name, const std::string& text) {
  EXPECT_EQ(read_text(bundle + "/" + name), text);
  bool listed = false;
  const oracle::Json manifest = oracle::read_json_file(bundle + "/manifest.json");
  for (const oracle::Json& f : manifest["files"]) {
    if (f["path"] != name) continue;
    listed = true;
    EXPECT_EQ(f["sha256"], oracle::sha256_file(bundle + "/" + name));
  }
  EXPECT_TRUE(listed) << name << " is not in the manifest";
}

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_SUPPORT_EVIDENCE_BUNDLE_HPP
