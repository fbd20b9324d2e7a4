// The API dimension in the reports: results.json's api fields, JUnit's classname, the matrix per
// API and compare's view of each API's context.
#include <gtest/gtest.h>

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
