// A case's rules and quality regressions in the run's own reports: rows "<case>@<rule>" in
// results.csv and failures.csv, lines of the case's text in junit.xml (never testcases of their
// own), and in index.html a table of rules per case, the regressions on top of its block, and
// both counted in the sentence and the gate's view a reader sees first.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <OpenImageIO/detail/pugixml/pugixml.hpp>

#include "page_checks.hpp"
#include "reports/deqp_csv.hpp"
#include "reports/gate_text.hpp"
#include "reports/writers.hpp"
#include "sample_results.hpp"

namespace glassay::reports {
namespace {

using testing::containsAll;
using testing::makeCase;

constexpr const char* kSharpness = "aniso.quality.sharpness_vs_ideal";

RuleResult rule(std::string name, Status s, std::string message = "", std::string gate = "") {
    return {std::move(name), s, std::move(message), "", std::move(gate)};
}

// A gated run as `run --against` leaves it: the sharpness case warned as its baseline says, but
// its RMS error at level 16 went from 0.47 to 8.4, which failed the rule and the case; a stencil
// case failed as listed, with one more rule failing; a passing case with two passing rules.
RunResults gatedRun() {
    RunResults r = testing::makeSampleResults();
    r.cases.clear();
    CaseResult sharp = makeCase(kSharpness, "aniso", Status::Fail, "sharper than the ideal");
    sharp.baseline = "Warn (ci/fails.txt:2)";
    sharp.gate = "fails the gate: a quality regression against old/results.json";
    sharp.rules = {rule("level_16", Status::Fail, "rms 8.4 over the bar 0.4\nper level",
                        "fails the gate: quality regression"),
                   rule("level_8", Status::ExpectedFail, "rms 0.5", "expected: ci/fails.txt:2")};
    sharp.regressions = {{"rms_error_k16_aniso16", "level_16", Better::Lower, 1, 0.47, 8.4}};
    r.cases.push_back(sharp);
    CaseResult stencil = makeCase("stencil.ops.all", "stencil", Status::Fail, "2 rules broken");
    stencil.rules = {rule("incr_wrap", Status::ExpectedFail, "wrapped to 1", "expected"),
                     rule("decr_wrap", Status::Fail, "stuck at <0>", "fails the gate: unlisted")};
    r.cases.push_back(stencil);
    CaseResult faces = makeCase("cubemap.faces", "cubemap", Status::Pass);
    faces.rules = {rule("px", Status::Pass), rule("nx", Status::Pass)};
    r.cases.push_back(faces);
    r.cases.push_back(makeCase("cubemap.faces.x", "cubemap", Status::Pass));
    return r;
}

TEST(RuleCsv, EveryRuleIsARowAfterItsCaseSortedAsDeqpRunnerSorts) {
    // Byte order: '.' sorts before '@', so cubemap.faces.x comes between cubemap.faces and its
    // rules, as in deqp-runner's own files.
    EXPECT_EQ(deqpResultsCsv(gatedRun()),
              "aniso.quality.sharpness_vs_ideal,Fail,0.250\n"
              "aniso.quality.sharpness_vs_ideal@level_16,Fail,0.000\n"
              "aniso.quality.sharpness_vs_ideal@level_8,ExpectedFail,0.000\n"
              "cubemap.faces,Pass,0.250\n"
              "cubemap.faces.x,Pass,0.250\n"
              "cubemap.faces@nx,Pass,0.000\n"
              "cubemap.faces@px,Pass,0.000\n"
              "stencil.ops.all,Fail,0.250\n"
              "stencil.ops.all@decr_wrap,Fail,0.000\n"
              "stencil.ops.all@incr_wrap,ExpectedFail,0.000\n");
    EXPECT_EQ(deqpFailuresCsv(gatedRun()),
              "aniso.quality.sharpness_vs_ideal,Fail\n"
              "aniso.quality.sharpness_vs_ideal@level_16,Fail\n"
              "stencil.ops.all,Fail\n"
              "stencil.ops.all@decr_wrap,Fail\n");
    EXPECT_EQ(deqpStatusName(rule("a", Status::UnexpectedPass)), "UnexpectedImprovement(Pass)");
    EXPECT_EQ(deqpStatusName(rule("a", Status::KnownFlake)), "KnownFlake");
}

TEST(RuleJunit, RulesAreLinesOfTheirCaseNotTestcases) {
    namespace pugi = OIIO::pugi;
    const std::string xml = renderJunit(gatedRun());
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_string(xml.c_str())) << xml;
    const pugi::xml_node suite = doc.document_element().child("testsuite");
    EXPECT_EQ(suite.attribute("tests").as_int(), 4);
    EXPECT_EQ(suite.attribute("failures").as_int(), 2);
    for (const pugi::xml_node c : suite.children("testcase"))
        EXPECT_EQ(std::string(c.attribute("name").value()).find('@'), std::string::npos);
    const std::string sharp =
        suite.find_child_by_attribute("testcase", "name", kSharpness).child("failure").text().get();
    EXPECT_NE(sharp.find("\nrule aniso.quality.sharpness_vs_ideal@level_16: fail: rms 8.4 over "
                         "the bar 0.4\n"),
              std::string::npos)
        << sharp;
    EXPECT_NE(sharp.find("\nquality regression aniso.quality.sharpness_vs_ideal@level_16: "
                         "rms_error_k16_aniso16 8.4, was 0.47 (lower is better; noise band 1)"),
              std::string::npos)
        << sharp;
    EXPECT_EQ(sharp.find("level_8"), std::string::npos) << sharp;  // expected: not news
    const std::string stencil = suite.find_child_by_attribute("testcase", "name", "stencil.ops.all")
                                    .child("failure")
                                    .text()
                                    .get();
    EXPECT_NE(stencil.find("rule stencil.ops.all@decr_wrap: fail: stuck at <0>"), std::string::npos)
        << stencil;
}

TEST(RuleFirstLook, CountsFailingRulesAndQualityRegressionsAndNamesTheFirst) {
    const FirstLook look = firstLook(gatedRun());
    EXPECT_EQ(look.text(),
              "2 unexpected failures, with 2 failing rules and 1 quality regression: start with "
              "aniso.quality.sharpness_vs_ideal@level_16, rms_error_k16_aniso16 8.4, was 0.47 "
              "(lower is better; noise band 1).");
    EXPECT_EQ(look.caseId, kSharpness);
    EXPECT_EQ(look.status, Status::Fail);

    RunResults rulesOnly = gatedRun();
    rulesOnly.cases.erase(rulesOnly.cases.begin());
    EXPECT_EQ(firstLook(rulesOnly).text(),
              "1 unexpected failure, with 1 failing rule: start with "
              "stencil.ops.all@decr_wrap (stuck at <0>).");

    rulesOnly.cases.push_back(makeCase("b.crash", "b", Status::Crash, "SIGSEGV"));
    EXPECT_EQ(firstLook(rulesOnly).text(),
              "1 case crashed or timed out (and 1 other unexpected failure, with 1 failing "
              "rule): start with b.crash, crash (SIGSEGV).");
}

// Results that did not pass through the gate (or an older one) may leave a case's status as it
// was: its failing rule or regression must fail the page's verdict all the same.
TEST(RuleFirstLook, AWarningWithAQualityRegressionStillLeadsThePage) {
    RunResults r = gatedRun();
    r.cases.resize(1);
    r.cases[0].status = Status::Warn;
    r.cases[0].rules.clear();
    r.cases.push_back(makeCase("dot3.basic", "dot3", Status::Warn, "soft"));
    EXPECT_EQ(firstLook(r).text(),
              "1 unexpected failure, with 1 quality regression: start with "
              "aniso.quality.sharpness_vs_ideal@level_16, rms_error_k16_aniso16 8.4, was 0.47 "
              "(lower is better; noise band 1).");
    const std::string html = renderHtml(r, "/nonexistent");
    EXPECT_TRUE(
        containsAll(html, {"<div class=\"verdict status-fail\">failed</div>",
                           "The gate fails: 1 unexpected result, with 1 quality regression.",
                           "<p class=\"failing\"><strong>Failing:</strong> <a "
                           "href=\"#case-0\">aniso.quality.sharpness_vs_ideal</a>"}));
    EXPECT_NE(html.find("id=\"case-0\" data-status=\"warn\" open>"), std::string::npos);
}

std::string caseBlock(const std::string& html, const std::string& id) {
    const auto at = html.find("<h3 class=\"case-id\">" + id + "</h3>");
    const auto begin = html.rfind("<details class=\"case", at);
    return at == std::string::npos ? "" : html.substr(begin, html.find("</details>", at) - begin);
}

TEST(RuleHtml, ACaseShowsItsRulesAndItsRegressionsFirst) {
    const std::string html = renderHtml(gatedRun(), "/nonexistent");
    const std::string sharp = caseBlock(html, kSharpness);
    ASSERT_FALSE(sharp.empty());
    EXPECT_TRUE(containsAll(
        sharp,
        {"<div class=\"regressions status-fail\"><strong>Quality regression against the earlier "
         "run</strong><ul class=\"plain\"><li><code>aniso.quality.sharpness_vs_ideal@level_16"
         "</code>: rms_error_k16_aniso16 8.4, was 0.47 (lower is better; noise band 1)</li>",
         "<table class=\"rules\"><caption>Rules (2)</caption>", "<th>gate</th>",
         "<tr class=\"status-fail\"><td><code>aniso.quality.sharpness_vs_ideal@level_16</code>"
         "</td><td><span class=\"badge status-fail\">fail</span></td>"
         "<td>rms 8.4 over the bar 0.4</td><td>fails the gate: quality regression</td></tr>",
         "<span class=\"badge status-expected_fail\">expected_fail</span>"}));
    EXPECT_EQ(sharp.find("per level"), std::string::npos);  // the first line only
    EXPECT_LT(sharp.find("class=\"regressions"), sharp.find("class=\"description\""));
    EXPECT_LT(sharp.find("class=\"message\""), sharp.find("class=\"rules\""));

    // Rules the gate said nothing about: no gate column; a case without rules: no table.
    const std::string faces = caseBlock(html, "cubemap.faces");
    EXPECT_NE(faces.find("<caption>Rules (2)</caption>"), std::string::npos);
    EXPECT_EQ(faces.find("<th>gate</th>"), std::string::npos);
    EXPECT_EQ(caseBlock(html, "cubemap.faces.x").find("class=\"rules\""), std::string::npos);
    EXPECT_EQ(faces.find("class=\"regressions"), std::string::npos);
}

TEST(RuleHtml, TheGatesViewCountsAndListsThem) {
    const std::string html = renderHtml(gatedRun(), "/nonexistent");
    EXPECT_TRUE(containsAll(
        html,
        {"The gate fails: 2 unexpected results, with 2 failing rules and 1 quality regression.",
         "<div class=\"gate-rule\"><span class=\"badge status-fail\">fail</span> "
         "<code>stencil.ops.all@decr_wrap</code>: stuck at &lt;0&gt;</div>",
         "<div class=\"gate-rule quality-regression\"><strong>quality regression</strong> "
         "<code>aniso.quality.sharpness_vs_ideal@level_16</code>: rms_error_k16_aniso16 8.4, was "
         "0.47 (lower is better; noise band 1)</div>",
         "start with <a href=\"#case-0\">aniso.quality.sharpness_vs_ideal</a>@level_16, "}));
    // All of it above the summary, where a reader starts.
    EXPECT_LT(html.find("stencil.ops.all@decr_wrap"), html.find("id=\"summary\""));
}

TEST(RuleHtml, RuleTextIsEscaped) {
    RunResults r = gatedRun();
    for (CaseResult& c : r.cases)
        for (RuleResult& x : c.rules) x.message = x.gate = testing::kMarkupRenderer;
    r.cases[0].regressions[0].metric = "<img src=x>";
    const std::string html = renderHtml(r, "/nonexistent");
    EXPECT_EQ(html.find("<script>document"), std::string::npos);
    EXPECT_EQ(html.find("<img src=x"), std::string::npos);
    EXPECT_NE(html.find("&lt;script&gt;document.body.dataset.pwned=1&lt;/script&gt;"),
              std::string::npos);
}

}  // namespace
}  // namespace glassay::reports
