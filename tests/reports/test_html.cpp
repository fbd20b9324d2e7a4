// index.html: self-contained, failures first, images embedded, and every string from the driver,
// the results or the file system escaped.
#include <fstream>
#include <regex>
#include <sstream>

#include <OpenImageIO/strutil.h>
#include <gtest/gtest.h>

#include "core/features.hpp"
#include "page_checks.hpp"
#include "reports/escape.hpp"
#include "reports/writers.hpp"
#include "sample_results.hpp"
#include "temp_dir.hpp"

namespace glassay::reports {
namespace {

using namespace testing;  // the sample runs and the page checks

// The position of a case's block; npos when absent.
std::size_t casePosition(const std::string& html, const std::string& id) {
    return html.find("<h3 class=\"case-id\">" + id + "</h3>");
}

TEST(Html, MarkupRendererIsShownAsText) {
    RunResults r = makeSampleResults();
    r.environment.gl_renderer = kMarkupRenderer;
    const std::string html = renderHtml(r, "/nonexistent");
    EXPECT_EQ(html.find("<script>document"), std::string::npos);
    EXPECT_EQ(html.find("<img src=x"), std::string::npos);
    EXPECT_EQ(html.find("onerror=\""), std::string::npos);
    EXPECT_NE(html.find(escapeHtml(kMarkupRenderer)), std::string::npos);
    EXPECT_EQ(countOf(html, "<script"), 1u);  // only ours
}

TEST(Html, EveryStringFromTheResultsIsEscaped) {
    const std::string evil = "<b class='evil'>\"&";
    RunResults r = makeSampleResults();
    Environment& e = r.environment;
    e.backend = e.gl_vendor = e.gl_version = e.glsl_version = e.host = e.glassay_version =
        e.started = evil;
    e.extensions.push_back(evil);
    e.limits[evil] = evil;
    CaseResult& c = r.cases[1];
    c.id = c.feature = c.description = c.message = evil;
    c.metrics[evil] = 1;
    c.info[evil] = evil;
    c.artifacts[evil] = evil + ".exr";
    c.artifacts["missing"] = evil + ".png";

    const std::string html = renderHtml(r, "/nonexistent");
    EXPECT_EQ(html.find("<b class"), std::string::npos);
    EXPECT_EQ(html.find("'evil'"), std::string::npos);
    EXPECT_GT(countOf(html, escapeHtml(evil)), 15u);
}

TEST(Html, IsSelfContained) {
    const std::string html = renderHtml(makeSampleResults(), "/nonexistent");
    EXPECT_EQ(html.find("http:"), std::string::npos);
    EXPECT_EQ(html.find("https:"), std::string::npos);
    EXPECT_EQ(html.find("<link"), std::string::npos);
    EXPECT_EQ(html.find("src=\"/"), std::string::npos);
    EXPECT_EQ(html.find("url("), std::string::npos);
    // Every src is inline data.
    const std::regex src(R"(src="([^"]*))");
    for (auto it = std::sregex_iterator(html.begin(), html.end(), src);
         it != std::sregex_iterator(); ++it)
        EXPECT_TRUE((*it)[1].str().starts_with("data:image/png;base64,")) << (*it)[1].str();
}

TEST(Html, ContentSecurityPolicyAllowsOnlyTheInlineNonce) {
    const std::string html = renderHtml(makeSampleResults(), "/nonexistent");
    const std::smatch csp = [&] {
        std::smatch m;
        std::regex_search(html, m, std::regex(R"(script-src 'nonce-([A-Za-z0-9+/=]+)')"));
        return m;
    }();
    ASSERT_FALSE(csp.empty());
    EXPECT_TRUE(containsAll(html, {"default-src 'none'", "<script nonce=\"" + csp[1].str() + "\">",
                                   "<style nonce=\"" + csp[1].str() + "\">"}));
    EXPECT_EQ(html.find(" style=\""), std::string::npos);  // the policy would block it
}

TEST(Html, ScriptInstallsOnErrorFirstAndSignalsReadyLast) {
    const std::string html = renderHtml(makeSampleResults(), "/nonexistent");
    const auto script = html.find("<script nonce=");
    const auto body = html.find('>', script) + 1;
    EXPECT_EQ(html.find_first_not_of(" \n", body), html.find("window.onerror", body));
    EXPECT_TRUE(containsAll(html, {"document.body.dataset.ready = '1'", "dataset.scriptErrors"}));
}

TEST(Html, FailuresComeFirstThenWarningsThenTheRest) {
    const std::string html = renderHtml(makeSampleResults(), "/nonexistent");
    const std::size_t fail = casePosition(html, "aniso.ratio");
    const std::size_t crash = casePosition(html, "stencil.wrap");
    const std::size_t timeout = casePosition(html, "cubemap.lod");
    const std::size_t warn = casePosition(html, "dot3.basic");
    const std::size_t pass = casePosition(html, "cubemap.faces");
    const std::size_t skip = casePosition(html, "stencil.ops");
    for (const std::size_t p : {fail, crash, timeout, warn, pass, skip})
        ASSERT_NE(p, std::string::npos);
    EXPECT_LT(fail, crash);  // stable: in run order within a group
    EXPECT_LT(crash, timeout);
    EXPECT_LT(timeout, warn);
    EXPECT_LT(warn, pass);
    EXPECT_LT(pass, skip);
}

TEST(Html, SummaryMatrixAndEnvironment) {
    const std::string html = renderHtml(makeSampleResults(), "/nonexistent");
    // Every feature of the feature list has its row, whether or not a case of it ran.
    for (std::string_view feature : core::kFeatures)
        EXPECT_NE(html.find("<tr><th>" + std::string(feature) + "</th>"), std::string::npos)
            << feature;
    EXPECT_TRUE(containsAll(
        html, {"<td class=\"count status-crash\">1</td>", "<summary>Extensions (2)</summary>",
               "GL_MAX_VIEWPORT_DIMS", "[16384,16384]", "llvmpipe (LLVM 15.0.6, 256 bits)",
               "<pre class=\"message\">ratio 2 != 16</pre>", "image-rendering: pixelated",
               ">failed</div>"}));
}

TEST(Html, PngArtifactsAreEmbeddedAndExrArtifactsLinked) {
    TempDir dir;
    std::filesystem::create_directories(dir.path() / "cases/cubemap.faces");
    const auto png = dir.path() / "cases/cubemap.faces/actual.png";
    writePng(png, core::Image8(7, 5, 4, 200));
    writeExr(dir.path() / "cases/cubemap.faces/actual.exr", core::ImageF(7, 5, 4, 0.5f));

    RunResults r = makeSampleResults();
    r.cases[0].artifacts = {{"actual", "cases/cubemap.faces/actual.png"},
                            {"expected", "cases/cubemap.faces/missing.png"},
                            {"actual_float", "cases/cubemap.faces/actual.exr"},
                            {"sneaky", "javascript:alert(1).exr"}};
    const std::string html = renderHtml(r, dir.path());
    EXPECT_NE(html.find("src=\"data:image/png;base64," +
                        OIIO::Strutil::base64_encode(fileBytes(png)) + "\""),
              std::string::npos);
    // A 7x5 image starts at 8x zoom so that it can be seen at all.
    EXPECT_TRUE(containsAll(html, {"<div class=\"images\" data-zoom=\"8\">",
                                   "width=\"56\" height=\"40\" data-w=\"7\" data-h=\"5\""}));
    EXPECT_EQ(countOf(html, "data:image/png"), 1u);
    EXPECT_TRUE(containsAll(html, {"<a href=\"cases/cubemap.faces/actual.exr\">", "not embedded"}));
    EXPECT_EQ(html.find("href=\"javascript:"), std::string::npos);
    // expected before actual, whatever the map order.
    EXPECT_GT(html.find("alt=\"actual\""), html.find("missing.png"));
}

// Expected, actual, error map: in that order, in one group at one zoom, each with its caption;
// a case that draws several times keeps each drawing's three together.
TEST(Html, ExpectedActualAndErrorMapShareOneZoomInThatOrder) {
    TempDir dir;
    const auto caseDir = dir.path() / "cases/cubemap.faces";
    std::filesystem::create_directories(caseDir);
    RunResults r = makeSampleResults();
    CaseResult& c = r.cases[0];
    c.artifacts.clear();
    for (const char* name : {"error", "actual", "expected", "scene", "error_alpha64",
                             "actual_alpha64", "expected_alpha64", "difference"}) {
        const bool exr = std::string(name) == "difference";
        const std::string file = std::string(name) + (exr ? ".exr" : ".png");
        if (exr)
            writeExr(caseDir / file, core::ImageF(16, 16, 4, 0.5f));
        else
            writePng(caseDir / file, core::Image8(16, 16, 4, 100));
        c.artifacts[name] = "cases/cubemap.faces/" + file;
    }
    c.captions = {{"expected", "expected: middle of the allowed interval per <pixel>"}};
    const std::string html = renderHtml(r, dir.path());
    const auto at = [&](const char* name) {
        return html.find(std::string("alt=\"") + name + "\"");
    };
    EXPECT_LT(at("expected"), at("actual"));
    EXPECT_LT(at("actual"), at("error"));
    EXPECT_LT(at("error"), at("expected_alpha64"));
    EXPECT_LT(at("expected_alpha64"), at("actual_alpha64"));
    EXPECT_LT(at("actual_alpha64"), at("error_alpha64"));
    EXPECT_LT(at("error_alpha64"), at("scene"));
    // One images group: every figure at the same initial zoom (16 px: 8x).
    EXPECT_EQ(countOf(html, "<div class=\"images\" data-zoom=\"8\">"), 1u);
    EXPECT_EQ(countOf(html, "width=\"128\" height=\"128\" data-w=\"16\" data-h=\"16\""), 7u);
    EXPECT_NE(html.find("<span class=\"what\">expected: middle of the allowed interval per "
                        "&lt;pixel&gt;</span>"),
              std::string::npos);
}

TEST(Html, FilesThatAreNotPngAreNotEmbeddedAsPng) {
    TempDir dir;
    std::ofstream(dir.path() / "fake.png") << "<svg onload=alert(1)>definitely not a png</svg>";
    RunResults r = makeSampleResults();
    r.cases[0].artifacts = {{"actual", "fake.png"}};
    const std::string html = renderHtml(r, dir.path());
    EXPECT_EQ(html.find("data:image"), std::string::npos);
    EXPECT_NE(html.find("not embedded"), std::string::npos);
}

TEST(Html, EmptyRunStillRenders) {
    const std::string html = renderHtml(RunResults{}, "/nonexistent");
    // The toolbar is there even without cases: the script needs it.
    EXPECT_TRUE(containsAll(html, {"No cases were run.", "id=\"toolbar\"", "</html>"}));
}

TEST(Html, WriteHtmlCreatesIndexHtml) {
    TempDir dir;
    writeHtml(dir.path(), makeSampleResults());
    const std::string html = fileBytes(dir.path() / "index.html");
    EXPECT_TRUE(html.starts_with("<!DOCTYPE html>"));
}

}  // namespace
}  // namespace glassay::reports
