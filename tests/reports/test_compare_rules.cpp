// compare at the level of a case's rules and quality metrics: a rule that got worse inside a case
// whose status stayed the same is a regression of its own row, and a quality metric worse than
// before beyond its noise band is a quality regression; both make compare exit 1.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "page_checks.hpp"
#include "reports/compare.hpp"
#include "sample_results.hpp"

namespace glassay::reports {
namespace {

using testing::makeCase;
using testing::runOf;

std::vector<std::string> ids(const std::vector<CaseChange>& changes) {
    std::vector<std::string> out;
    for (const CaseChange& c : changes) out.push_back(c.id);
    return out;
}

constexpr const char* kMetric = "rms_error_k16_aniso16";

// aniso's sharpness case as both Mesa drivers report it: warn, one rule, its RMS error against
// the ideal declared lower-is-better with a noise band of 1.
CaseResult sharpness(double rms, double band = 1, Better better = Better::Lower) {
    CaseResult c = makeCase("aniso.quality.sharpness_vs_ideal", "aniso", Status::Warn,
                            "sharper than the ideal allows at 2 levels");
    c.rules = {{"level_16", Status::Warn, "rms 0.47 over the bar 0.4", "", ""}};
    c.metrics = {{kMetric, rms}};
    c.quality = {{kMetric, QualityMetric{"level_16", better, band}}};
    return c;
}

TEST(CompareQuality, AMetricWorseBeyondItsBandIsARegressionThatFailsCompare) {
    const Comparison c = compareRuns(runOf({sharpness(0.47)}), runOf({sharpness(8.4)}), 0.05);
    EXPECT_TRUE(c.regressions.empty());  // the case and its rule still warn
    ASSERT_EQ(c.quality.size(), 1u);
    EXPECT_EQ(c.quality[0].id, "aniso.quality.sharpness_vs_ideal@level_16");
    EXPECT_EQ(c.quality[0].regression.metric, kMetric);
    EXPECT_DOUBLE_EQ(c.quality[0].regression.oldValue, 0.47);
    EXPECT_DOUBLE_EQ(c.quality[0].regression.newValue, 8.4);
    EXPECT_TRUE(hasRegressions(c));
    EXPECT_TRUE(c.drifts.empty());  // reported once, as the regression
    EXPECT_EQ(c.unchanged, 0u);

    const std::string text = renderCompareText(c);
    EXPECT_EQ(text.substr(0, text.find('\n')),
              "compare: 0 regressions, 1 quality regression, 0 fixes, 0 new, 0 removed, "
              "0 coverage changes, 0 reclassified, 0 environment differences, 0 metric drifts "
              "beyond 5 %; 0 of 1 cases unchanged");
    EXPECT_NE(text.find("\nquality regression aniso.quality.sharpness_vs_ideal@level_16: "
                        "rms_error_k16_aniso16 8.4, was 0.47 (lower is better; noise band 1)\n"),
              std::string::npos)
        << text;
}

TEST(CompareQuality, WithinTheBandIsNoRegressionButStillADrift) {
    const Comparison c = compareRuns(runOf({sharpness(0.47)}), runOf({sharpness(0.77)}), 0.05);
    EXPECT_TRUE(c.quality.empty());
    EXPECT_FALSE(hasRegressions(c));
    ASSERT_EQ(c.drifts.size(), 1u);  // +64 %: information, as before
    EXPECT_EQ(c.drifts[0].metric, kMetric);
    EXPECT_EQ(c.unchanged, 1u);
    // Better by far is no regression either.
    EXPECT_TRUE(
        compareRuns(runOf({sharpness(8.4)}), runOf({sharpness(0.47)}), 0.05).quality.empty());
}

TEST(CompareQuality, HigherIsBetter) {
    const auto compare = [](double before, double after) {
        return compareRuns(runOf({sharpness(before, 0.1, Better::Higher)}),
                           runOf({sharpness(after, 0.1, Better::Higher)}), 0.05);
    };
    const Comparison worse = compare(0.9, 0.5);
    ASSERT_EQ(worse.quality.size(), 1u);
    EXPECT_EQ(worse.quality[0].regression.describe(),
              "rms_error_k16_aniso16 0.5, was 0.9 (higher is better; noise band 0.1)");
    EXPECT_TRUE(hasRegressions(worse));
    EXPECT_TRUE(compare(0.5, 0.9).quality.empty());
    EXPECT_TRUE(compare(0.9, 0.85).quality.empty());  // within the band
}

TEST(CompareQuality, TheNewRunsDeclarationsWinAndTheOldOnesFillIn) {
    // The new run dropped its declaration: the old one still judges the metric.
    CaseResult undeclared = sharpness(8.4);
    undeclared.quality.clear();
    EXPECT_EQ(compareRuns(runOf({sharpness(0.47)}), runOf({undeclared}), 0.05).quality.size(), 1u);
    // The new run widened the band: its word counts.
    EXPECT_TRUE(compareRuns(runOf({sharpness(0.47, 0.1)}), runOf({sharpness(8.4, 10)}), 0.05)
                    .quality.empty());
    // A metric of the case as a whole is named by the case's id.
    CaseResult wholeBefore = sharpness(0.47), wholeAfter = sharpness(8.4);
    wholeAfter.quality[kMetric].rule = "";
    const Comparison c = compareRuns(runOf({wholeBefore}), runOf({wholeAfter}), 0.05);
    ASSERT_EQ(c.quality.size(), 1u);
    EXPECT_EQ(c.quality[0].id, "aniso.quality.sharpness_vs_ideal");
}

// A failing case with two rules, as the runs had them.
CaseResult withRules(Status caseStatus, std::vector<RuleResult> rules) {
    CaseResult c = makeCase("stencil.ops.all", "stencil", caseStatus, "rules broken");
    c.rules = std::move(rules);
    return c;
}

TEST(CompareRules, ARuleNewlyFailingInAFailingCaseIsARegression) {
    const Comparison c = compareRuns(
        runOf({withRules(Status::Fail, {{"incr_wrap", Status::Fail, "wrapped to 1", "", ""},
                                        {"decr_wrap", Status::Pass, "", "", ""}})}),
        runOf({withRules(Status::Fail, {{"incr_wrap", Status::Fail, "wrapped to 1", "", ""},
                                        {"decr_wrap", Status::Fail, "stuck at 0\nmore", "", ""}})}),
        0.05);
    EXPECT_EQ(ids(c.regressions), std::vector<std::string>{"stencil.ops.all@decr_wrap"});
    EXPECT_EQ(c.regressions[0].oldStatus, Status::Pass);
    EXPECT_EQ(c.regressions[0].newStatus, Status::Fail);
    EXPECT_EQ(c.regressions[0].newMessage, "stuck at 0");
    EXPECT_TRUE(hasRegressions(c));
    EXPECT_EQ(c.unchanged, 0u);
    EXPECT_NE(renderCompareText(c).find(
                  "\nregression stencil.ops.all@decr_wrap: pass -> fail: stuck at 0\n"),
              std::string::npos);
}

TEST(CompareRules, AFixedRuleAndAReclassifiedOne) {
    const Comparison c = compareRuns(
        runOf({withRules(Status::Fail,
                         {{"a", Status::Fail, "x", "", ""}, {"b", Status::Fail, "y", "", ""}})}),
        runOf({withRules(Status::ExpectedFail, {{"a", Status::Pass, "", "", ""},
                                                {"b", Status::ExpectedFail, "y", "", ""}})}),
        0.05);
    EXPECT_TRUE(c.regressions.empty());
    EXPECT_EQ(ids(c.fixes), std::vector<std::string>{"stencil.ops.all@a"});
    EXPECT_EQ(ids(c.reclassified),
              (std::vector<std::string>{"stencil.ops.all", "stencil.ops.all@b"}));
    EXPECT_FALSE(hasRegressions(c));
}

TEST(CompareRules, ARuleOneSideLacksCountsAsPassWhereThatSidesCasePassed) {
    // The old run passed without rules (written before the case had them): a failing rule now is
    // a regression, a passing one no change.
    const Comparison fromPass = compareRuns(
        runOf({makeCase("stencil.ops.all", "stencil", Status::Pass)}),
        runOf({withRules(Status::Fail,
                         {{"a", Status::Fail, "x", "", ""}, {"b", Status::Pass, "", "", ""}})}),
        0.05);
    EXPECT_EQ(ids(fromPass.regressions),
              (std::vector<std::string>{"stencil.ops.all", "stencil.ops.all@a"}));
    EXPECT_TRUE(fromPass.added.empty());
    // The old case failed: which of its checks did is not known, so its rules are new rows.
    const Comparison fromFail = compareRuns(
        runOf({makeCase("stencil.ops.all", "stencil", Status::Fail, "broken")}),
        runOf({withRules(Status::Fail,
                         {{"a", Status::Fail, "x", "", ""}, {"b", Status::Pass, "", "", ""}})}),
        0.05);
    EXPECT_TRUE(fromFail.regressions.empty());
    EXPECT_EQ(ids(fromFail.added),
              (std::vector<std::string>{"stencil.ops.all@a", "stencil.ops.all@b"}));
    EXPECT_FALSE(hasRegressions(fromFail));
    // A rule the new run dropped from a case that passes now: fixed.
    const Comparison dropped =
        compareRuns(runOf({withRules(Status::Fail, {{"a", Status::Fail, "x", "", ""}})}),
                    runOf({makeCase("stencil.ops.all", "stencil", Status::Pass)}), 0.05);
    EXPECT_EQ(ids(dropped.fixes),
              (std::vector<std::string>{"stencil.ops.all", "stencil.ops.all@a"}));
    // Either side skipped: the case's coverage change says it all.
    const Comparison skipped =
        compareRuns(runOf({makeCase("stencil.ops.all", "stencil", Status::Skip)}),
                    runOf({withRules(Status::Fail, {{"a", Status::Fail, "x", "", ""}})}), 0.05);
    EXPECT_EQ(ids(skipped.coverage), std::vector<std::string>{"stencil.ops.all"});
    EXPECT_TRUE(skipped.added.empty() && skipped.regressions.empty());
}

TEST(CompareRules, TheImagesOfAStillFailingCaseComeWithItsFirstWorseRule) {
    CaseResult before =
        withRules(Status::Fail, {{"a", Status::Pass, "", "", ""}, {"b", Status::Pass, "", "", ""}});
    before.status = Status::Fail;
    CaseResult after = withRules(
        Status::Fail, {{"a", Status::Fail, "x", "", ""}, {"b", Status::Fail, "y", "", ""}});
    before.artifacts = after.artifacts = {{"actual", "cases/stencil.ops.all/actual.png"}};
    const Comparison c = compareRuns(runOf({before}), runOf({after}), 0.05);
    ASSERT_EQ(c.regressions.size(), 2u);
    EXPECT_EQ(c.regressions[0].newArtifacts, after.artifacts);
    EXPECT_TRUE(c.regressions[1].newArtifacts.empty());
}

TEST(CompareRules, ThePageListsQualityRegressionsAndCountsThemInItsVerdict) {
    const Comparison c = compareRuns(runOf({sharpness(0.47)}), runOf({sharpness(8.4)}), 0.05);
    const std::string html = renderCompareHtml(c, "/nonexistent", "/nonexistent");
    EXPECT_TRUE(testing::containsAll(
        html, {"<div class=\"verdict status-fail\">1 quality regression</div>",
               "<h2>Quality regressions (1)</h2>",
               "<td><code>aniso.quality.sharpness_vs_ideal@level_16</code></td>"
               "<td>rms_error_k16_aniso16</td><td>0.47</td><td class=\"change\">8.4</td>"
               "<td>lower</td><td>1</td>",
               "<span class=\"label\">quality regressions</span>"}));
    EXPECT_LT(html.find("id=\"regressions\""), html.find("id=\"quality\""));
    EXPECT_LT(html.find("id=\"quality\""), html.find("id=\"fixes\""));
}

}  // namespace
}  // namespace glassay::reports
