// The compare page: before/after images embedded from both runs, every string escaped, and the
// same self-contained, nonce-only page as index.html.
#include <fstream>
#include <regex>
#include <sstream>

#include <OpenImageIO/strutil.h>
#include <gtest/gtest.h>

#include "page_checks.hpp"
#include "reports/compare.hpp"
#include "reports/escape.hpp"
#include "reports/writers.hpp"
#include "sample_results.hpp"
#include "temp_dir.hpp"

namespace glassay::reports {
namespace {

using namespace testing;  // the sample runs and the page checks

TEST(CompareHtml, BeforeAndAfterImagesSideBySide) {
    TempDir oldDir, newDir;
    for (const auto* dir : {&oldDir, &newDir})
        std::filesystem::create_directories(dir->path() / "cases/x");
    writePng(oldDir.path() / "cases/x/actual.png", core::Image8(8, 8, 4, 10));
    writePng(newDir.path() / "cases/x/actual.png", core::Image8(8, 8, 4, 250));
    writePng(newDir.path() / "cases/x/error.png", core::Image8(8, 8, 1, 255));

    CaseResult before = makeCase("x", "a", Status::Pass);
    before.artifacts = {{"actual", "cases/x/actual.png"}};
    CaseResult after = makeCase("x", "a", Status::Fail, "it broke");
    after.artifacts = {{"actual", "cases/x/actual.png"},
                       {"error", "cases/x/error.png"},
                       {"float", "cases/x/actual.exr"}};
    const Comparison c = compareRuns(runOf({before}), runOf({after}), 0.05);
    const std::string html = renderCompareHtml(c, oldDir.path(), newDir.path());

    const std::string oldPng =
        OIIO::Strutil::base64_encode(fileBytes(oldDir.path() / "cases/x/actual.png"));
    const std::string newPng =
        OIIO::Strutil::base64_encode(fileBytes(newDir.path() / "cases/x/actual.png"));
    ASSERT_NE(oldPng, newPng);
    const auto oldAt = html.find("src=\"data:image/png;base64," + oldPng + "\"");
    const auto newAt = html.find("src=\"data:image/png;base64," + newPng + "\"");
    ASSERT_NE(oldAt, std::string::npos);
    ASSERT_NE(newAt, std::string::npos);
    EXPECT_LT(oldAt, newAt);  // before on the left
    EXPECT_TRUE(containsAll(
        html, {"alt=\"actual (before)\"", "alt=\"actual (after)\"", "alt=\"error (after)\""}));
    EXPECT_EQ(countOf(html, "data:image/png"), 3u);
    EXPECT_EQ(html.find("actual.exr"), std::string::npos);  // browsers cannot show EXR
    EXPECT_TRUE(
        containsAll(html, {"<pre class=\"message\">it broke</pre>", ">1 regression</div>"}));
}

TEST(CompareHtml, MissingImagesArePlaceholdersNotLinks) {
    CaseResult before = makeCase("x", "a", Status::Fail);
    before.artifacts = {{"actual", "cases/x/actual.png"}};
    CaseResult after = makeCase("x", "a", Status::Pass);
    after.artifacts = before.artifacts;
    const std::string html = renderCompareHtml(compareRuns(runOf({before}), runOf({after}), 0.05),
                                               "/nonexistent", "/nonexistent");
    EXPECT_EQ(countOf(html, "not embedded"), 2u);
    EXPECT_EQ(html.find("href=\"cases/"), std::string::npos);  // would not resolve from here
}

TEST(CompareHtml, EveryStringIsEscapedAndOnlyOurScriptRuns) {
    const std::string evil = "<b class='evil'>\"&";
    RunResults before =
        runOf({makeCase(evil, evil, Status::Pass), makeCase("gone" + evil, "a", Status::Pass)});
    before.cases[0].metrics[evil] = 1;
    RunResults after = runOf({makeCase(evil, evil, Status::Fail, evil),
                              makeCase("new" + evil, "a", Status::Skip, evil)});
    after.cases[0].metrics[evil] = 2;
    after.environment.gl_renderer = kMarkupRenderer;
    after.environment.gl_vendor = evil;
    after.environment.extensions.push_back(evil);
    after.environment.limits[evil] = evil;
    const std::string html =
        renderCompareHtml(compareRuns(before, after, 0.05), "/nonexistent", "/nonexistent");
    EXPECT_EQ(html.find("<b class"), std::string::npos);
    EXPECT_EQ(html.find("'evil'"), std::string::npos);
    EXPECT_EQ(html.find("<script>document"), std::string::npos);
    EXPECT_EQ(html.find("<img src=x"), std::string::npos);
    EXPECT_GE(countOf(html, escapeHtml(evil)), 8u);
    EXPECT_EQ(countOf(html, "<script"), 1u);

    std::smatch nonce;
    ASSERT_TRUE(
        std::regex_search(html, nonce, std::regex(R"(script-src 'nonce-([A-Za-z0-9+/=]+)')")));
    EXPECT_TRUE(
        containsAll(html, {"default-src 'none'", "<script nonce=\"" + nonce[1].str() + "\">"}));
    EXPECT_EQ(html.find(" style=\""), std::string::npos);
    EXPECT_EQ(html.find("http:"), std::string::npos);
    EXPECT_EQ(html.find("https:"), std::string::npos);
}

TEST(CompareHtml, SectionsForEveryKindOfChange) {
    CaseResult sharp = makeCase("aniso.sharp", "aniso", Status::Pass);
    sharp.metrics = {{"sharpness", 1.0}};
    CaseResult sharpAfter = sharp;
    sharpAfter.metrics = {{"sharpness", 0.5}};
    RunResults before = runOf({sharp, makeCase("s", "a", Status::Pass)});
    RunResults after = runOf({sharpAfter, makeCase("s", "a", Status::Skip, "no stencil bits")});
    after.environment.extensions.clear();
    const std::string html =
        renderCompareHtml(compareRuns(before, after, 0.05), "/nonexistent", "/nonexistent");
    for (const char* id : {"summary", "regressions", "fixes", "coverage", "reclassified", "new",
                           "removed", "environment", "drifts"})
        EXPECT_NE(html.find(std::string("<section class=\"panel\" id=\"") + id + "\">"),
                  std::string::npos)
            << id;
    EXPECT_TRUE(containsAll(
        html, {">no regressions</div>", "<h2>Coverage changes (1)</h2>", "no stencil bits",
               "-50.0 %", "<h3 class=\"sub\">Extensions removed (2)</h3>"}));
}

TEST(CompareHtml, WriteCompareHtmlCreatesIndexHtml) {
    TempDir out;
    const RunResults r = makeSampleResults();
    writeCompareHtml(out.path(), compareRuns(r, r, 0.05), "/nonexistent", "/nonexistent");
    EXPECT_TRUE(fileBytes(out.path() / "index.html").starts_with("<!DOCTYPE html>"));
}

}  // namespace
}  // namespace glassay::reports
