// junit.xml: structure parsed back with a real XML parser, counts, and escaping of anything a
// driver or a message can contain.
#include <gtest/gtest.h>

// OpenImageIO installs pugixml header-only in its own namespace; a real parser is a far better
// check of well-formedness than string matching.
#include <OpenImageIO/detail/pugixml/pugixml.hpp>

#include "reports/writers.hpp"
#include "sample_results.hpp"
#include "temp_dir.hpp"

namespace glassay::reports {
namespace {

namespace pugi = OIIO::pugi;

struct ParsedJunit {
    pugi::xml_document doc;
    pugi::xml_node suite;
    pugi::xml_node testcase(const std::string& name) const {
        return suite.find_child_by_attribute("testcase", "name", name.c_str());
    }
};

void parse(const std::string& xml, ParsedJunit& out) {
    const pugi::xml_parse_result result = out.doc.load_string(xml.c_str());
    ASSERT_TRUE(result) << result.description() << " at offset " << result.offset << "\n" << xml;
    ASSERT_STREQ(out.doc.document_element().name(), "testsuites");
    out.suite = out.doc.document_element().child("testsuite");
    ASSERT_TRUE(out.suite);
}

TEST(Junit, OneSuiteWithCountsAndOneTestcasePerCase) {
    ParsedJunit junit;
    parse(renderJunit(testing::makeSampleResults()), junit);
    EXPECT_STREQ(junit.suite.attribute("name").value(), "glassay");
    EXPECT_EQ(junit.suite.attribute("tests").as_int(), 6);
    EXPECT_EQ(junit.suite.attribute("failures").as_int(), 3);  // fail, crash, timeout
    EXPECT_EQ(junit.suite.attribute("errors").as_int(), 0);
    EXPECT_EQ(junit.suite.attribute("skipped").as_int(), 1);
    EXPECT_STREQ(junit.suite.attribute("time").value(), "3.500");
    EXPECT_EQ(std::distance(junit.suite.children("testcase").begin(),
                            junit.suite.children("testcase").end()),
              6);
    EXPECT_EQ(junit.doc.document_element().attribute("tests").as_int(), 6);

    const pugi::xml_node pass = junit.testcase("cubemap.faces");
    EXPECT_STREQ(pass.attribute("classname").value(), "glassay.cubemap");
    EXPECT_STREQ(pass.attribute("time").value(), "0.250");
    EXPECT_FALSE(pass.first_child());
}

TEST(Junit, StatusesMapToFailureSkippedAndSystemOut) {
    ParsedJunit junit;
    parse(renderJunit(testing::makeSampleResults()), junit);

    const pugi::xml_node fail = junit.testcase("aniso.ratio").child("failure");
    ASSERT_TRUE(fail);
    EXPECT_STREQ(fail.attribute("type").value(), "fail");
    EXPECT_STREQ(fail.attribute("message").value(), "ratio 2 != 16");
    EXPECT_STREQ(fail.text().get(), "ratio 2 != 16");

    const pugi::xml_node crash = junit.testcase("stencil.wrap").child("failure");
    EXPECT_STREQ(crash.attribute("type").value(), "crash");
    EXPECT_STREQ(crash.attribute("message").value(), "SIGSEGV in glDraw");
    const pugi::xml_node timeout = junit.testcase("cubemap.lod").child("failure");
    EXPECT_STREQ(timeout.attribute("type").value(), "timeout");

    const pugi::xml_node skip = junit.testcase("stencil.ops");
    EXPECT_STREQ(skip.child("skipped").attribute("message").value(), "no stencil bits");
    EXPECT_FALSE(skip.child("failure"));

    const pugi::xml_node warn = junit.testcase("dot3.basic");
    EXPECT_FALSE(warn.child("failure"));
    EXPECT_NE(std::string(warn.child("system-out").text().get()).find("slightly off"),
              std::string::npos);
}

TEST(Junit, MarkupAndControlCharactersAreEscaped) {
    RunResults r = testing::makeSampleResults();
    r.environment.gl_renderer = testing::kMarkupRenderer;
    r.cases[1].id = "id with \"quotes\" & <tags>";
    r.cases[1].message = "line1\nline2 </failure><evil/> \x01\x02\x1b[0m\x0b\x0c tail ]]>";
    const std::string xml = renderJunit(r);
    for (const char bad : {'\x01', '\x02', '\x1b', '\x0b', '\x0c'})
        EXPECT_EQ(xml.find(bad), std::string::npos) << int(bad);
    EXPECT_EQ(xml.find("<evil/>"), std::string::npos);
    EXPECT_EQ(xml.find("<script>"), std::string::npos);

    ParsedJunit junit;
    parse(xml, junit);
    const pugi::xml_node failure = junit.testcase("id with \"quotes\" & <tags>").child("failure");
    ASSERT_TRUE(failure);
    const std::string message = failure.attribute("message").value();
    EXPECT_NE(message.find("line1\nline2 </failure><evil/>"), std::string::npos) << message;
    EXPECT_NE(message.find(" tail ]]>"), std::string::npos) << message;
    const pugi::xml_node renderer =
        junit.suite.child("properties").find_child_by_attribute("property", "name", "gl_renderer");
    EXPECT_STREQ(renderer.attribute("value").value(), testing::kMarkupRenderer);
}

TEST(Junit, GateStatusesCountAsTheGateDoes) {
    ParsedJunit junit;
    parse(renderJunit(testing::makeGateResults()), junit);
    EXPECT_EQ(junit.suite.attribute("tests").as_int(), 6);
    EXPECT_EQ(junit.suite.attribute("failures").as_int(), 2);  // fail and unexpected_pass
    EXPECT_EQ(junit.suite.attribute("skipped").as_int(), 0);

    const pugi::xml_node unexpected = junit.testcase("stencil.wrap").child("failure");
    ASSERT_TRUE(unexpected);
    EXPECT_STREQ(unexpected.attribute("type").value(), "unexpected_pass");
    const std::string message = unexpected.attribute("message").value();
    EXPECT_NE(message.find("Crash (ci/fails.txt:7)"), std::string::npos) << message;
    EXPECT_NE(message.find("remove that line from the baseline"), std::string::npos) << message;

    // Retries that ended alike make one line, and the message is not repeated.
    const std::string retried = junit.testcase("cubemap.lod").child("failure").text().get();
    EXPECT_NE(retried.find("unexpected fail on all 3 attempts"), std::string::npos) << retried;
    EXPECT_NE(retried.find("\n3 attempts, identical: fail, 1.00 s to 1.50 s"), std::string::npos)
        << retried;
    EXPECT_EQ(retried.find("lod off"), retried.rfind("lod off")) << retried;
    EXPECT_EQ(retried.find("\n  3: "), std::string::npos) << retried;

    for (const char* id : {"aniso.ratio", "dot3.basic", "stencil.ops"}) {
        const pugi::xml_node c = junit.testcase(id);
        EXPECT_FALSE(c.child("failure")) << id;
        EXPECT_FALSE(c.child("skipped")) << id;
        EXPECT_NE(std::string(c.child("system-out").text().get()).find("gate: "), std::string::npos)
            << id;
    }
    const std::string expected = junit.testcase("aniso.ratio").child("system-out").text().get();
    EXPECT_TRUE(expected.starts_with("expected_fail: ratio 2 != 16")) << expected;
    EXPECT_NE(expected.find("baseline: Fail (ci/fails.txt:3)"), std::string::npos) << expected;
    const std::string flake = junit.testcase("dot3.basic").child("system-out").text().get();
    EXPECT_NE(flake.find("\n  2: pass (0.250 s)"), std::string::npos) << flake;
}

TEST(Junit, GateTextIsEscaped) {
    RunResults r = testing::makeGateResults();
    for (CaseResult& c : r.cases) {
        c.gate = c.baseline = "</failure><evil/> \x01";
        for (Attempt& a : c.attempts) a.message = "]]></system-out><evil/>";
    }
    const std::string xml = renderJunit(r);
    EXPECT_EQ(xml.find("<evil/>"), std::string::npos);
    EXPECT_EQ(xml.find('\x01'), std::string::npos);
    ParsedJunit junit;
    parse(xml, junit);
}

TEST(Junit, WriteJunitCreatesTheFile) {
    testing::TempDir dir;
    writeJunit(dir.path(), testing::makeSampleResults());
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "junit.xml"));
}

}  // namespace
}  // namespace glassay::reports
