// `imsmc evidence`: the bundle is complete, its manifest hashes are the files' SHA-256, and two
// runs with the same inputs give the same bytes except manifest.json's "created" timestamp.
#include <gtest/gtest.h>

#include <filesystem>

#include "imsmc/oracle/json_io.hpp"
#include "imsmc/oracle/sha256.hpp"
#include "support/run_command.hpp"

namespace imsmc::oracle {
namespace {
namespace fs = std::filesystem;

TEST(Evidence, BundleIsCompleteHashedAndReproducible) {
  const std::string dir = test::make_temp_dir("evidence");
  for (const char* run : {"a", "b"}) {
    const auto r = test::run_imsmc({"evidence", "--out", dir + "/" + run, "--cases", "600", "--seed", "5"});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  }
  const Json manifest = read_json_file(dir + "/a/manifest.json");
  EXPECT_EQ(manifest["seeds"]["campaign"], 5);
  ASSERT_GT(manifest["files"].size(), 10u);
  for (const char* must : {"report.md", "report.html", "campaign/diff.json", "designs/paper1-continuous.json"}) {
    bool listed = false;
    for (const Json& f : manifest["files"]) listed = listed || f["path"] == must;
    EXPECT_TRUE(listed) << must;
  }
  for (const Json& f : manifest["files"]) {
    const std::string rel = f["path"];
    EXPECT_EQ(f["sha256"], sha256_file(dir + "/a/" + rel)) << rel;
    EXPECT_EQ(test::read_text(dir + "/a/" + rel), test::read_text(dir + "/b/" + rel)) << rel << " differs between runs";
  }
  Json ma = manifest, mb = read_json_file(dir + "/b/manifest.json");
  ma.erase("created");
  mb.erase("created");
  EXPECT_EQ(ma, mb);
  const std::string report = test::read_text(dir + "/a/report.md");
  EXPECT_NE(report.find("K_ok = false"), std::string::npos) << "paper 1's K = 45 with Q = 100 I is flagged";
  EXPECT_NE(report.find("Traceability"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Evidence, FailedRunLeavesNothing) {
  const std::string dir = test::make_temp_dir("evidence");
  // --cases 0 means the default; an unknown option is a usage error before anything is written.
  const auto r = test::run_imsmc({"evidence", "--out", dir + "/x", "--cases", "-3"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir + "/x"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace imsmc::oracle
