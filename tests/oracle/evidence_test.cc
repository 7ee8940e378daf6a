// `imsmc evidence`: the bundle is complete, its manifest hashes are the files' SHA-256, and two
// runs with the same inputs give the same bytes except manifest.json's "created" timestamp.
#include <gtest/gtest.h>

#include <filesystem>

#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/io/sha256.hpp"
#include "support/run_command.hpp"
#include "support/shared_evidence_bundle.hpp"

namespace imsmc::oracle {
namespace {
namespace fs = std::filesystem;

TEST(Evidence, BundleIsCompleteHashedAndReproducible) {
  // Bundle a: the shared one. Bundle b: the same inputs again, in another process at another time.
  const std::string& a = test::shared_evidence_bundle();
  const std::string dir = test::make_temp_dir("evidence");
  const std::string b = dir + "/b";
  const auto r = test::run_imsmc(test::shared_evidence_bundle_arguments(b));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const Json manifest = read_json_file(a + "/manifest.json");
  EXPECT_EQ(manifest["seeds"]["campaign"], 5);
  ASSERT_GT(manifest["files"].size(), 10u);
  for (const char* must : {"report.md", "report.html", "campaign/diff.json", "designs/paper1-continuous.json",
                           "certificates/paper1-continuous.double.json", "certificates/paper2-block-control.float.json",
                           "scenarios/paper1-discrete/trace.csv", "scenarios/paper2-observer/summary.json",
                           "scenarios/paper2-open-loop/plots.gp"}) {
    bool listed = false;
    for (const Json& f : manifest["files"]) listed = listed || f["path"] == must;
    EXPECT_TRUE(listed) << must;
  }
  for (const Json& f : manifest["files"]) {
    const std::string rel = f["path"];
    EXPECT_EQ(f["sha256"], sha256_file(a + "/" + rel)) << rel;
    EXPECT_EQ(test::read_text(a + "/" + rel), test::read_text(b + "/" + rel)) << rel << " differs between runs";
  }
  Json ma = manifest, mb = read_json_file(b + "/manifest.json");
  ma.erase("created");
  mb.erase("created");
  EXPECT_EQ(ma, mb);
  // Nothing in the bundle escapes the manifest.
  std::size_t on_disk = 0;
  for (const auto& entry : fs::recursive_directory_iterator(a)) {
    if (!entry.is_regular_file() || entry.path().filename() == "manifest.json") continue;
    ++on_disk;
    const std::string rel = fs::relative(entry.path(), a).string();
    bool listed = false;
    for (const Json& f : manifest["files"]) listed = listed || f["path"] == rel;
    EXPECT_TRUE(listed) << rel << " is in the bundle but not in the manifest";
  }
  EXPECT_EQ(on_disk, manifest["files"].size());
  // Certificates: the paper's own continuous configuration is refuted on the gain hypothesis,
  // and each certificate re-checks from its own JSON (the bundle lists "yes" for every one).
  const Json cert = read_json_file(a + "/certificates/paper1-continuous.double.json");
  EXPECT_FALSE(cert["all_proved"].get<bool>());
  EXPECT_TRUE(read_json_file(a + "/certificates/paper1-discrete.float.json")["all_proved"].get<bool>());
  const std::string report = test::read_text(a + "/report.md");
  EXPECT_NE(report.find("pr_continuous.gain_hypothesis"), std::string::npos);
  EXPECT_EQ(report.find("| NO |"), std::string::npos) << "a certificate did not re-check";
  // Every figure the report links exists in the bundle, and every section link has its anchor
  // in report.html.
  const std::string html = test::read_text(a + "/report.html");
  for (std::size_t at = report.find("]("); at != std::string::npos; at = report.find("](", at + 2)) {
    const std::string link = report.substr(at + 2, report.find(')', at) - at - 2);
    if (link.rfind('#', 0) == 0) EXPECT_NE(html.find("id=\"" + link.substr(1) + "\""), std::string::npos) << link;
    else EXPECT_TRUE(fs::exists(a + "/" + link)) << link;
  }
  EXPECT_NE(report.find("K_ok = false"), std::string::npos) << "paper 1's K = 45 with Q = 100 I is flagged";
  EXPECT_NE(report.find("Traceability"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Evidence, VerifyDetectsEveryChangedMissingOrExtraFile) {
  const std::string dir = test::make_temp_dir("evidence");
  const std::string bundle = dir + "/bundle";
  test::copy_shared_evidence_bundle(bundle);  // a copy: this test changes its files
  const auto verify = [&] { return test::run_imsmc({"evidence", "--verify", bundle}); };
  const auto intact = verify();
  EXPECT_EQ(intact.exit_code, 0) << intact.out << intact.err;
  EXPECT_TRUE(Json::parse(intact.out)["intact"].get<bool>());
  // One byte of one file changed.
  const std::string report = bundle + "/report.md";
  const std::string original = test::read_text(report);
  test::write_text(report, original + " ");
  auto r = verify();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(Json::parse(r.out)["changed"], Json::array({"report.md"})) << r.out;
  test::write_text(report, original);
  EXPECT_EQ(verify().exit_code, 0) << "restored";
  // A file removed, a file added.
  const std::string trace = bundle + "/scenarios/paper1-discrete/trace.csv";
  const std::string kept = test::read_text(trace);
  fs::remove(trace);
  r = verify();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(Json::parse(r.out)["missing"], Json::array({"scenarios/paper1-discrete/trace.csv"})) << r.out;
  test::write_text(trace, kept);
  test::write_text(bundle + "/designs/extra.json", "{}");
  r = verify();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(Json::parse(r.out)["extra"], Json::array({"designs/extra.json"})) << r.out;
  // No manifest: not a bundle.
  EXPECT_EQ(test::run_imsmc({"evidence", "--verify", dir}).exit_code, 2);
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
