// index.html for a gated run: the gate's view first, in the gate's order, with each case's reason,
// baseline entry and attempts; the shards of a merged run; the gate's statuses only when present.
#include <gtest/gtest.h>

#include "page_checks.hpp"
#include "reports/escape.hpp"
#include "reports/gate_text.hpp"
#include "reports/writers.hpp"
#include "sample_results.hpp"

namespace glassay::reports {
namespace {

using namespace testing;  // the sample runs and the page checks

std::size_t casePosition(const std::string& html, const std::string& id) {
    return html.find("<h3 class=\"case-id\">" + id + "</h3>");
}

std::string gateSection(const std::string& html) {
    const auto begin = html.find("<section class=\"panel\" id=\"gate\">");
    const auto end = html.find("</section>", begin);
    return begin == std::string::npos ? "" : html.substr(begin, end - begin);
}

TEST(HtmlGate, GateSectionComesFirstInTheGatesOrder) {
    const std::string html = renderHtml(makeGateResults(), "/nonexistent");
    const std::string gate = gateSection(html);
    ASSERT_FALSE(gate.empty());
    EXPECT_LT(html.find("id=\"gate\""), html.find("id=\"summary\""));
    const auto at = [&](const char* id) { return gate.find(std::string("\">") + id + "</a>"); };
    // unexpected (fail, unexpected_pass in run order), flakes, expected, the rest
    for (const char* id : {"stencil.wrap", "cubemap.lod", "dot3.basic", "stencil.ops",
                           "aniso.ratio", "cubemap.faces"})
        ASSERT_NE(at(id), std::string::npos) << id;
    EXPECT_LT(at("stencil.wrap"), at("cubemap.lod"));
    EXPECT_LT(at("cubemap.lod"), at("dot3.basic"));
    EXPECT_LT(at("dot3.basic"), at("stencil.ops"));
    EXPECT_LT(at("stencil.ops"), at("aniso.ratio"));
    EXPECT_LT(at("aniso.ratio"), at("cubemap.faces"));
    EXPECT_NE(gate.find("The gate fails: 2 unexpected results."), std::string::npos);
    EXPECT_NE(gate.find("<h3>Flakes <span class=\"count\">(2)</span></h3>"), std::string::npos);

    // The case blocks follow the same order, and their anchors match the gate's links.
    EXPECT_LT(casePosition(html, "cubemap.lod"), casePosition(html, "dot3.basic"));
    EXPECT_LT(casePosition(html, "stencil.ops"), casePosition(html, "aniso.ratio"));
    EXPECT_LT(casePosition(html, "aniso.ratio"), casePosition(html, "cubemap.faces"));
    EXPECT_NE(gate.find("<a class=\"gate-id\" href=\"#case-0\">stencil.wrap</a>"),
              std::string::npos);
    EXPECT_NE(html.find("id=\"case-0\" data-status=\"unexpected_pass\""), std::string::npos);
}

TEST(HtmlGate, ReasonsBaselinesAndAttempts) {
    const std::string html = renderHtml(makeGateResults(), "/nonexistent");
    EXPECT_TRUE(
        containsAll(html, {"fails the gate: ci/fails.txt:7 lists it as Crash but it ended pass",
                           "baseline: <code>Crash (ci/fails.txt:7)</code>",
                           "<strong>Baseline:</strong> <code>Fail (ci/fails.txt:3)</code>",
                           "<caption>Attempts (2)</caption>"}));
    // Three attempts that ended alike: one line, the message once per place it is shown (the
    // gate's list and the case's block), not once per attempt as well.
    EXPECT_EQ(html.find("<caption>Attempts (3)</caption>"), std::string::npos);
    EXPECT_NE(html.find("<p class=\"attempts identical\">3 attempts, identical: fail, 1.00 s to "
                        "1.50 s</p>"),
              std::string::npos);
    EXPECT_EQ(countOf(html, "lod off"), 2u);
    // First line of each attempt's message only.
    EXPECT_NE(html.find("<td>first try: off by 3</td>"), std::string::npos);
    EXPECT_EQ(html.find("second line"), std::string::npos);
    // A stale baseline line from the gate's setup is shown.
    EXPECT_NE(html.find("ci/fails.txt:9 gone.case"), std::string::npos);
    // Flakes start open so that they are seen.
    EXPECT_TRUE(
        containsAll(html, {"data-status=\"flake\" open>", "data-status=\"expected_fail\">"}));
}

TEST(HtmlGate, VerdictMatrixAndFiltersIncludeTheGateStatuses) {
    const std::string html = renderHtml(makeGateResults(), "/nonexistent");
    EXPECT_NE(html.find(">failed</div>"), std::string::npos);  // unexpected_pass fails the gate
    for (const char* s : {"expected_fail", "unexpected_pass", "known_flake", "flake"}) {
        EXPECT_NE(html.find(std::string("<th>") + s + "</th>"), std::string::npos) << s;
        EXPECT_NE(html.find(std::string("data-status=\"") + s + "\" checked>"), std::string::npos)
            << s;
        EXPECT_NE(html.find(std::string(".status-") + s + " {"), std::string::npos) << s;
    }
    EXPECT_NE(html.find("<td class=\"count status-unexpected_pass\">1</td>"), std::string::npos);
}

TEST(HtmlGate, OnlyFlakesLeftPassesWithFlakes) {
    RunResults r = makeGateResults();
    std::erase_if(r.cases, [](const CaseResult& c) { return isFailure(c.status); });
    const std::string html = renderHtml(r, "/nonexistent");
    EXPECT_TRUE(containsAll(
        html, {">passed with flakes</div>", "The gate passes, with 2 flaky cases to look at."}));
}

TEST(HtmlGate, ARunWithoutTheGateShowsOnlyTheClassicStatuses) {
    const std::string html = renderHtml(makeSampleResults(), "/nonexistent");
    for (const char* s : {"expected_fail", "unexpected_pass", "known_flake", "flake"}) {
        EXPECT_EQ(html.find(std::string("<th>") + s + "</th>"), std::string::npos) << s;
        EXPECT_EQ(html.find(std::string("data-status=\"") + s + "\""), std::string::npos) << s;
    }
    EXPECT_TRUE(containsAll(html, {"<th>timeout</th>", "The gate fails: 3 unexpected results."}));
    EXPECT_EQ(html.find("Shards ("), std::string::npos);
}

TEST(HtmlGate, ShardsOfAMergedRun) {
    const std::string html = renderHtml(makeGateResults(), "/nonexistent");
    EXPECT_TRUE(
        containsAll(html, {"<h3 class=\"sub\">Shards (2)</h3>",
                           "<tr><td>1/2</td><td>llvmpipe (LLVM 15.0.6, 256 bits)</td>",
                           "<td>runner-2</td><td>2024-05-01T12:00:00Z</td><td>3.50 s</td>"}));
}

// Identical means the same status and the same message every time; the one line names the
// attempts' message only where it is not the case's own.
TEST(HtmlGate, IdenticalAttemptsAreSaidOnce) {
    CaseResult c = testing::makeCase("a.case", "a", Status::Fail, "off by 3");
    c.attempts = {{Status::Fail, "off by 3", 0.5}, {Status::Fail, "off by 3", 0.5}};
    EXPECT_TRUE(attemptsIdentical(c.attempts));
    EXPECT_EQ(identicalAttemptsLine(c), "2 attempts, identical: fail, 0.50 s each");
    c.message = "the case's own summary";
    EXPECT_EQ(identicalAttemptsLine(c), "2 attempts, identical: fail, 0.50 s each: off by 3");
    c.attempts[1].message = "off by 4";
    EXPECT_FALSE(attemptsIdentical(c.attempts));
    c.attempts[1] = {Status::Crash, "off by 3", 0.5};
    EXPECT_FALSE(attemptsIdentical(c.attempts));
    EXPECT_FALSE(attemptsIdentical({c.attempts[0]}));  // one attempt: nothing to say
}

TEST(HtmlGate, GateStringsAreEscaped) {
    const std::string evil = "<b class='evil'>\"&";
    RunResults r = makeGateResults();
    for (CaseResult& c : r.cases) {
        c.gate = c.baseline = evil;
        for (Attempt& a : c.attempts) a.message = evil;
    }
    r.environment.shards[0]["gl_renderer"] = evil;
    r.environment.shards[0]["shard"] = evil;
    r.environment.shards[1] = "not an object";  // foreign data must not break the page
    r.gate[evil] = {evil};
    const std::string html = renderHtml(r, "/nonexistent");
    EXPECT_EQ(html.find("<b class"), std::string::npos);
    EXPECT_EQ(html.find("'evil'"), std::string::npos);
    EXPECT_TRUE(containsAll(html, {escapeHtml(evil), "<tr><td>2</td><td>-</td>"}));
}

}  // namespace
}  // namespace glassay::reports
