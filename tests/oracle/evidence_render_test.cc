// report.html as an assessor sees it: a small bundle from the real `imsmc evidence`, rendered in
// headless Chromium. A copy of the report with a probe script appended (beside it, so every
// relative link resolves as in the report) records, once the page has loaded, whether each image
// decoded (complete && naturalWidth > 0), whether the verdict, the table of contents and every
// contents link's target are there, and whether the embedded style applies (table borders,
// right-aligned numbers); --dump-dom prints the DOM with that record. A control image that does
// not exist must be reported as not loaded, so the check itself is shown to fail when it should.
// Chromium missing is a failure (scripts/install-deps installs it), never a skip.
#include <gtest/gtest.h>

#include <filesystem>

#include "imsmc/oracle/io/json_io.hpp"
#include "support/run_command.hpp"
#include "support/shared_evidence_bundle.hpp"

namespace imsmc::oracle {
namespace {
namespace fs = std::filesystem;

const char* const kChromium = "/usr/bin/chromium";

const char* const kProbe = R"(<img id="imsmc-control" src="no-such-figure.png" alt="control" style="display:none">
<script>
window.addEventListener('load', function () {
  const images = [];
  for (const img of document.images) {
    images.push({src: img.getAttribute('src'), id: img.id, loaded: img.complete && img.naturalWidth > 0});
  }
  const links = Array.from(document.querySelectorAll('nav.toc a'));
  const broken = links.filter(a => !document.getElementById(a.getAttribute('href').slice(1))).map(a => a.getAttribute('href'));
  const td = document.querySelector('td');
  const num = document.querySelector('td.num');
  const verdict = document.getElementById('verdict');
  const designs = document.getElementById('designs-of-the-default-configurations');
  const record = {
    images: images,
    toc_links: links.length,
    broken_toc_links: broken,
    verdict_heading: verdict !== null,
    verdict_before_designs: verdict !== null && designs !== null &&
        (verdict.compareDocumentPosition(designs) & Node.DOCUMENT_POSITION_FOLLOWING) !== 0,
    overall: (document.body.innerText.match(/Overall: (PASS|FAIL)/) || [null, null])[1],
    unfilled_placeholders: document.body.innerText.indexOf('{{') >= 0,
    td_border: td ? getComputedStyle(td).borderTopStyle : null,
    num_align: num ? getComputedStyle(num).textAlign : null
  };
  const pre = document.createElement('pre');
  pre.id = 'imsmc-render-check';
  pre.textContent = JSON.stringify(record);
  document.body.appendChild(pre);
});
</script>
)";

TEST(EvidenceRender, EveryImageLoadsInHeadlessChromiumAndTheVerdictAndContentsAreThere) {
  ASSERT_TRUE(fs::exists(kChromium)) << kChromium
                                     << " is missing: the report render test needs Chromium (Debian package "
                                        "chromium, installed by scripts/install-deps)";
  const std::string dir = test::make_temp_dir("evidence-render");
  const std::string bundle = dir + "/bundle";
  test::copy_shared_evidence_bundle(bundle);  // a copy: the probe page is written beside the report
  std::string page = test::read_text(bundle + "/report.html");
  const auto body_end = page.rfind("</body>");
  ASSERT_NE(body_end, std::string::npos);
  page.insert(body_end, kProbe);
  test::write_text(bundle + "/render-check.html", page);
  const auto r = test::run_program(kChromium, {"--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                                               "--user-data-dir=" + dir + "/profile", "--dump-dom",
                                               "file://" + fs::absolute(bundle + "/render-check.html").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string open = "<pre id=\"imsmc-render-check\">";
  const auto at = r.out.find(open);
  ASSERT_NE(at, std::string::npos) << "the probe did not run (no load event?):\n" << r.out.substr(0, 2000) << r.err;
  std::string text = r.out.substr(at + open.size(), r.out.find("</pre>", at) - at - open.size());
  for (auto q = text.find("&quot;"); q != std::string::npos; q = text.find("&quot;", q)) text.replace(q, 6, "\"");
  for (auto q = text.find("&amp;"); q != std::string::npos; q = text.find("&amp;", q + 1)) text.replace(q, 5, "&");
  const Json record = Json::parse(text);
  std::size_t figures = 0;
  bool control_seen = false;
  for (const Json& img : record["images"]) {
    if (img["id"] == "imsmc-control") {
      control_seen = true;
      EXPECT_FALSE(img["loaded"].get<bool>()) << "a missing image was reported as loaded: the check cannot fail";
      continue;
    }
    ++figures;
    EXPECT_TRUE(img["loaded"].get<bool>()) << img["src"] << " did not load in Chromium";
  }
  EXPECT_TRUE(control_seen);
  // Every figure the bundle holds is shown (the manifest lists the scenarios' PNGs).
  std::size_t pngs = 0;
  const Json manifest = read_json_file(bundle + "/manifest.json");
  for (const Json& f : manifest["files"]) {
    const std::string path = f["path"];
    pngs += path.size() > 4 && path.compare(path.size() - 4, 4, ".png") == 0;
  }
  EXPECT_GT(pngs, 0u);
  EXPECT_EQ(figures, pngs) << "every PNG of the bundle is one image of the report";
  EXPECT_TRUE(record["verdict_heading"].get<bool>());
  EXPECT_TRUE(record["verdict_before_designs"].get<bool>()) << "the verdict opens the report";
  EXPECT_EQ(record["overall"], "PASS");
  EXPECT_GE(record["toc_links"].get<int>(), 8) << "the table of contents lists the sections";
  EXPECT_EQ(record["broken_toc_links"], Json::array()) << "a contents link without its anchor";
  EXPECT_FALSE(record["unfilled_placeholders"].get<bool>());
  EXPECT_EQ(record["td_border"], "solid") << "the embedded style gives the tables borders";
  EXPECT_EQ(record["num_align"], "right") << "numbers are right-aligned";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace imsmc::oracle
