// The API dimension in the reports: results.json's api fields, JUnit's classname, the matrix by
// API and per API, and compare's view of each API's context.
#include <gtest/gtest.h>

#include "page_checks.hpp"
#include "reports/compare.hpp"
#include "reports/writers.hpp"
#include "sample_results.hpp"

namespace glassay::reports {
namespace {

RunResults twoApiRun() {
    RunResults r = testing::makeSampleResults();
    CaseResult es = testing::makeCase("gles1.cubemap.faces", "cubemap", Status::Fail, "off");
    es.api = "gles1";
    r.cases.push_back(es);
    r.environment.apis = nlohmann::json::array(
        {{{"api", "gl"}, {"available", true}, {"gl_version", r.environment.gl_version}},
         {{"api", "gles1"},
          {"available", true},
          {"gl_renderer", "llvmpipe"},
          {"gl_version", "OpenGL ES-CM 1.1 Mesa 22.3.6"},
          {"extensions", {"GL_OES_texture_cube_map"}}}});
    return r;
}

// Cube maps on all four APIs, failing only on gles3 (listed before gles1 on purpose), a warn on
// glcore and a skipped stencil case on gles1.
RunResults fourApiRun() {
    RunResults r;
    auto add = [&](const std::string& api, const std::string& id, const std::string& feature,
                   Status status) {
        CaseResult c = testing::makeCase(api == "gl" ? id : api + "." + id, feature, status);
        c.api = api;
        r.cases.push_back(c);
    };
    for (const char* api : {"glcore", "gles3", "gles1", "gl"}) {
        add(api, "cubemap.faces", "cubemap", Status::Pass);
        add(api, "cubemap.lod", "cubemap", Status::Pass);
    }
    r.cases[2].status = Status::Fail;   // gles3.cubemap.faces
    r.cases[3].status = Status::Crash;  // gles3.cubemap.lod
    r.cases[1].status = Status::Warn;   // glcore.cubemap.lod
    add("gles1", "stencil.ops", "stencil", Status::Skip);
    return r;
}

// The <td> of the table by API for `feature` on `api`, up to its </td>; "" when there is none.
std::string cellOf(const std::string& page, const std::string& feature, const std::string& api) {
    const auto at = page.find("title=\"" + feature + " on " + api + "\"");
    if (at == std::string::npos) return "";
    const auto start = page.rfind("<td", at);
    return page.substr(start, page.find("</td>", at) + 5 - start);
}

TEST(Apis, TheMatrixShowsEachFeatureByApiSideBySide) {
    const std::string page = renderHtml(fourApiRun(), "");
    const auto matrix = page.find("<h2>Conformance matrix</h2>\n");
    ASSERT_NE(matrix, std::string::npos);
    // First in the section, the APIs in glassay's order whatever order the cases came in.
    EXPECT_EQ(page.find("<table class=\"matrix by-api\" id=\"matrix-apis\">"),
              matrix + std::string("<h2>Conformance matrix</h2>\n").size());
    const auto gl = page.find("<abbr title=\"gl: desktop OpenGL, compatibility profile\">gl<");
    const auto gles1 = page.find("<abbr title=\"gles1: OpenGL ES 1.1\">gles1<");
    const auto gles3 = page.find("<abbr title=\"gles3: OpenGL ES 3.x\">gles3<");
    const auto core = page.find("<abbr title=\"glcore: desktop OpenGL, core profile\">glcore<");
    EXPECT_TRUE(gl < gles1 && gles1 < gles3 && gles3 < core && core != std::string::npos) << page;

    EXPECT_EQ(cellOf(page, "cubemap", "gles3"),
              "<td class=\"cell status-fail\" title=\"cubemap on gles3\"><a "
              "href=\"#matrix-gles3\">1 fail &middot; 1 crash of 2</a></td>");
    EXPECT_EQ(cellOf(page, "cubemap", "gl"),
              "<td class=\"cell status-pass\" title=\"cubemap on gl\"><a "
              "href=\"#matrix-gl\">2 pass</a></td>");
    EXPECT_NE(cellOf(page, "cubemap", "gles1").find("status-pass"), std::string::npos);
    EXPECT_NE(cellOf(page, "cubemap", "glcore")
                  .find("status-pass\" title=\"cubemap on glcore\"><a "
                        "href=\"#matrix-glcore\">1 pass &middot; 1 warn<"),
              std::string::npos);
    EXPECT_NE(cellOf(page, "stencil", "gles1")
                  .find("status-skip\" title=\"stencil on gles1\"><a "
                        "href=\"#matrix-gles1\">skipped (1)<"),
              std::string::npos);
    EXPECT_NE(cellOf(page, "stencil", "gl").find("class=\"zero\""), std::string::npos);
    EXPECT_NE(cellOf(page, "stencil", "gl").find(">not run<"), std::string::npos);
    EXPECT_NE(cellOf(page, "all features", "gles1").find("2 pass &middot; 1 skipped<"),
              std::string::npos);
    EXPECT_NE(cellOf(page, "all features", "gles3").find("status-fail"), std::string::npos);

    // Each cell's link has its table, in the same order.
    EXPECT_TRUE(testing::containsAll(
        page,
        {"id=\"matrix-gl\">", "id=\"matrix-gles1\">", "id=\"matrix-gles3\">gles3: OpenGL ES 3.x",
         "id=\"matrix-glcore\">glcore: desktop OpenGL, core profile"}));
    EXPECT_LT(page.find("id=\"matrix-gles3\">"), page.find("id=\"matrix-glcore\">"));
}

TEST(Apis, ADesktopRunHasNoTableByApi) {
    const std::string page = renderHtml(testing::makeSampleResults(), "");
    EXPECT_EQ(page.find("matrix-apis"), std::string::npos);
    EXPECT_EQ(page.find("by-api"), std::string::npos);
    EXPECT_EQ(testing::countOf(page, "<table class=\"matrix\">"), 1u);
}

TEST(Apis, EachCaseAndTheEnvironmentCarryTheirApi) {
    const RunResults back = resultsFromJson(toJson(twoApiRun()));
    EXPECT_EQ(back.cases.front().api, "gl");
    EXPECT_EQ(back.cases.back().api, "gles1");
    EXPECT_EQ(back.environment.api, "gl");
    EXPECT_EQ(back.environment.apis.size(), 2u);
}

TEST(Apis, FilesFromBeforeTheApiFieldAreDesktopGl) {
    nlohmann::json j = toJson(testing::makeSampleResults());
    j["environment"].erase("api");
    j["environment"].erase("apis");
    for (auto& c : j["cases"]) c.erase("api");
    const RunResults back = resultsFromJson(j);
    EXPECT_EQ(back.environment.api, "gl");
    EXPECT_TRUE(back.environment.apis.empty());
    for (const CaseResult& c : back.cases) EXPECT_EQ(c.api, "gl");
}

TEST(Apis, JunitNamesTheApiInTheClassnameExceptForDesktop) {
    const std::string xml = renderJunit(twoApiRun());
    EXPECT_NE(xml.find("classname=\"glassay.cubemap\" name=\"cubemap.faces\""), std::string::npos);
    EXPECT_NE(xml.find("classname=\"glassay.gles1.cubemap\" name=\"gles1.cubemap.faces\""),
              std::string::npos)
        << xml;
    EXPECT_NE(xml.find("<property name=\"api\" value=\"gl\"/>"), std::string::npos);
    EXPECT_NE(xml.find("<property name=\"gles1.gl_version\" value=\"OpenGL ES-CM 1.1 Mesa "
                       "22.3.6\"/>"),
              std::string::npos)
        << xml;
}

TEST(Apis, TheMatrixHasOneTablePerApiAndADesktopRunJustOne) {
    const std::string two = renderHtml(twoApiRun(), "");
    EXPECT_NE(two.find("id=\"matrix-gl\""), std::string::npos);
    EXPECT_NE(two.find("id=\"matrix-gles1\">gles1: OpenGL ES 1.1"), std::string::npos);
    EXPECT_NE(two.find("Contexts per API"), std::string::npos);
    EXPECT_NE(two.find("OpenGL ES-CM 1.1 Mesa 22.3.6"), std::string::npos);
    const std::string one = renderHtml(testing::makeSampleResults(), "");
    EXPECT_EQ(one.find("id=\"matrix-gl\""), std::string::npos);
    EXPECT_EQ(one.find("Contexts per API"), std::string::npos);
}

TEST(Apis, JunitAndCompareTreatEveryApiAlike) {
    RunResults before = fourApiRun();
    before.environment.apis = nlohmann::json::array();
    for (const char* api : {"gl", "gles1", "gles3", "glcore"})
        before.environment.apis.push_back({{"api", api}, {"available", true}, {"gl_version", "1"}});
    const std::string xml = renderJunit(before);
    for (const char* api : {"gles1", "gles3", "glcore"}) {
        const std::string id = std::string(api) + ".cubemap.faces";
        EXPECT_NE(xml.find("classname=\"glassay." + std::string(api) + ".cubemap\" name=\"" + id),
                  std::string::npos)
            << api;
        EXPECT_NE(xml.find("name=\"" + std::string(api) + ".gl_version\""), std::string::npos);
    }
    RunResults after = before;
    after.environment.apis[2]["gl_version"] = "2";
    after.environment.apis[3]["extensions"] = {"GL_KHR_debug"};
    const Comparison c = compareRuns(before, after, 0.05);
    ASSERT_EQ(c.environment.fields.size(), 1u);
    EXPECT_EQ(c.environment.fields[0].field, "apis.gles3.gl_version");
    EXPECT_EQ(c.environment.extensionsAdded, (std::vector<std::string>{"glcore: GL_KHR_debug"}));
}

TEST(Apis, CompareReportsAnotherApisContextAndExtensions) {
    const RunResults before = twoApiRun();
    RunResults after = twoApiRun();
    after.environment.apis[1]["gl_version"] = "OpenGL ES-CM 1.1 Mesa 25.0.7";
    after.environment.apis[1]["extensions"] = {"GL_OES_texture_cube_map", "GL_OES_stencil_wrap"};
    const Comparison c = compareRuns(before, after, 0.05);
    bool version = false;
    for (const FieldChange& f : c.environment.fields)
        version = version || (f.field == "apis.gles1.gl_version" &&
                              f.newValue == "OpenGL ES-CM 1.1 Mesa 25.0.7");
    EXPECT_TRUE(version);
    EXPECT_EQ(c.environment.extensionsAdded,
              (std::vector<std::string>{"gles1: GL_OES_stencil_wrap"}));
    EXPECT_TRUE(compareRuns(before, twoApiRun(), 0.05).environment.empty());
}

}  // namespace
}  // namespace glassay::reports
