// compareRuns and the stdout summary: what counts as a regression, a fix, a coverage change, an
// environment difference and a metric drift.
#include <cmath>
#include <initializer_list>
#include <limits>
#include <optional>
#include <utility>

#include <gtest/gtest.h>

#include "reports/compare.hpp"
#include "sample_results.hpp"

namespace glassay::reports {
namespace {

using testing::makeCase;
using testing::makeSampleResults;
using testing::runOf;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<std::string> ids(const std::vector<CaseChange>& changes) {
    std::vector<std::string> out;
    for (const CaseChange& c : changes) out.push_back(c.id);
    return out;
}

TEST(Compare, SeverityRanksEveryStatusButSkip) {
    EXPECT_EQ(severity(Status::Pass), 0);
    EXPECT_EQ(severity(Status::UnexpectedPass), 0);
    EXPECT_EQ(severity(Status::Warn), 1);
    EXPECT_EQ(severity(Status::Flake), 1);
    EXPECT_EQ(severity(Status::KnownFlake), 1);
    EXPECT_EQ(severity(Status::ExpectedFail), 3);
    EXPECT_EQ(severity(Status::Fail), 3);
    EXPECT_EQ(severity(Status::Timeout), 4);
    EXPECT_EQ(severity(Status::Crash), 5);
    EXPECT_EQ(severity(Status::Skip), std::nullopt);
}

// A case in two runs: its status (none: not in that run) and message before and after.
struct Transition {
    const char* id;
    std::optional<Status> before, after;
    const char* beforeMessage = "";
    const char* afterMessage = "";
};

// The runs before and after, each with the cases the transitions put in it, in table order.
std::pair<RunResults, RunResults> runsOf(std::initializer_list<Transition> transitions) {
    std::vector<CaseResult> before, after;
    for (const Transition& t : transitions) {
        if (t.before) before.push_back(makeCase(t.id, "a", *t.before, t.beforeMessage));
        if (t.after) after.push_back(makeCase(t.id, "a", *t.after, t.afterMessage));
    }
    return {runOf(std::move(before)), runOf(std::move(after))};
}

TEST(Compare, SortsEveryChangedCaseIntoOneList) {
    constexpr std::nullopt_t absent = std::nullopt;
    const auto [before, after] = runsOf({
        {"a.worse", Status::Pass, Status::Fail, "", "face +X sampled where -X\nsecond line"},
        {"a.crashes", Status::Warn, Status::Crash},
        {"a.known_then_timeout", Status::ExpectedFail, Status::Timeout},
        {"a.better", Status::Fail, Status::Warn, "broken"},
        {"a.baselined", Status::Fail, Status::ExpectedFail},
        {"a.now_skipped", Status::Pass, Status::Skip, "", "no stencil"},
        {"a.now_run", Status::Skip, Status::Fail, "no stencil"},
        {"a.same", Status::Fail, Status::Fail},
        {"a.gone", Status::Crash, absent, "SIGSEGV"},
        {"a.fresh", absent, Status::Pass},
    });
    const Comparison c = compareRuns(before, after, 0.05);
    EXPECT_EQ(ids(c.regressions),
              (std::vector<std::string>{"a.worse", "a.crashes", "a.known_then_timeout"}));
    EXPECT_EQ(ids(c.fixes), std::vector<std::string>{"a.better"});
    EXPECT_EQ(ids(c.reclassified), std::vector<std::string>{"a.baselined"});
    EXPECT_EQ(ids(c.coverage), (std::vector<std::string>{"a.now_skipped", "a.now_run"}));
    EXPECT_EQ(ids(c.added), std::vector<std::string>{"a.fresh"});
    EXPECT_EQ(ids(c.removed), std::vector<std::string>{"a.gone"});
    EXPECT_EQ(c.unchanged, 1u);
    EXPECT_EQ(c.oldCases, 9u);
    EXPECT_EQ(c.newCases, 9u);
    EXPECT_TRUE(hasRegressions(c));

    const CaseChange& worse = c.regressions[0];
    EXPECT_EQ(worse.oldStatus, Status::Pass);
    EXPECT_EQ(worse.newStatus, Status::Fail);
    EXPECT_EQ(worse.newMessage, "face +X sampled where -X");  // the first line only
    EXPECT_EQ(c.fixes[0].oldMessage, "broken");
    EXPECT_EQ(c.added[0].oldStatus, std::nullopt);
    EXPECT_EQ(c.removed[0].newStatus, std::nullopt);
    EXPECT_EQ(c.removed[0].oldMessage, "SIGSEGV");
}

TEST(Compare, PassAndUnexpectedPassAreNotAFix) {
    const Comparison c = compareRuns(runOf({makeCase("x", "a", Status::UnexpectedPass)}),
                                     runOf({makeCase("x", "a", Status::Pass)}), 0.05);
    EXPECT_TRUE(c.fixes.empty());
    EXPECT_EQ(ids(c.reclassified), std::vector<std::string>{"x"});
    EXPECT_FALSE(hasRegressions(c));
}

TEST(Compare, IdenticalRunsHaveNoChanges) {
    const RunResults r = makeSampleResults();
    const Comparison c = compareRuns(r, r, 0.05);
    EXPECT_FALSE(hasRegressions(c));
    EXPECT_TRUE(c.fixes.empty() && c.coverage.empty() && c.added.empty() && c.removed.empty());
    EXPECT_TRUE(c.environment.empty());
    EXPECT_TRUE(c.drifts.empty());
    EXPECT_EQ(c.unchanged, r.cases.size());
}

TEST(Compare, ArtifactsOfBothSidesAreKept) {
    CaseResult before = makeCase("x", "a", Status::Pass);
    before.artifacts = {{"actual", "cases/x/actual.png"}};
    CaseResult after = makeCase("x", "a", Status::Fail);
    after.artifacts = {{"actual", "cases/x/actual.png"}, {"error", "cases/x/error.png"}};
    const Comparison c = compareRuns(runOf({before}), runOf({after}), 0.05);
    ASSERT_EQ(c.regressions.size(), 1u);
    EXPECT_EQ(c.regressions[0].oldArtifacts, before.artifacts);
    EXPECT_EQ(c.regressions[0].newArtifacts, after.artifacts);
}

TEST(Compare, ARepeatedIdCountsOnce) {
    const Comparison c = compareRuns(
        runOf({makeCase("x", "a", Status::Pass)}),
        runOf({makeCase("x", "a", Status::Fail), makeCase("x", "a", Status::Pass)}), 0.05);
    EXPECT_EQ(c.regressions.size(), 1u);
    EXPECT_EQ(c.newCases, 1u);
}

TEST(Compare, EnvironmentDifferences) {
    RunResults before = makeSampleResults(), after = makeSampleResults();
    after.environment.gl_renderer = "llvmpipe (LLVM 16.0.0, 256 bits)";
    after.environment.gl_version = "4.5 Mesa 23.1";
    after.environment.glassay_version = "0.2.0";
    after.environment.extensions = {"GL_ARB_texture_cube_map", "GL_ARB_new"};
    after.environment.limits["GL_MAX_TEXTURE_SIZE"] = 16384;
    after.environment.limits["GL_MAX_NEW"] = 4;
    // Never differences: every two runs differ in them.
    after.environment.host = "elsewhere";
    after.environment.started = "2025-01-01T00:00:00Z";
    after.environment.duration_s = 99;

    const EnvironmentDiff d = compareRuns(before, after, 0.05).environment;
    std::vector<std::string> fields;
    for (const FieldChange& f : d.fields) fields.push_back(f.field);
    EXPECT_EQ(fields,
              (std::vector<std::string>{"gl_renderer", "gl_version", "glassay_version",
                                        "limits.GL_MAX_NEW", "limits.GL_MAX_TEXTURE_SIZE"}));
    EXPECT_EQ(d.fields[0].oldValue, "llvmpipe (LLVM 15.0.6, 256 bits)");
    EXPECT_EQ(d.fields[3].oldValue, "absent");
    EXPECT_EQ(d.fields[3].newValue, "4");
    EXPECT_EQ(d.fields[4].oldValue, "8192");
    EXPECT_EQ(d.fields[4].newValue, "16384");
    EXPECT_EQ(d.extensionsAdded, std::vector<std::string>{"GL_ARB_new"});
    EXPECT_EQ(d.extensionsRemoved, std::vector<std::string>{"GL_EXT_texture_filter_anisotropic"});
    EXPECT_EQ(d.size(), 7u);
}

TEST(Compare, LimitsEqualAsNumbersAreNotDifferences) {
    RunResults before = makeSampleResults(), after = makeSampleResults();
    after.environment.limits["GL_MAX_TEXTURE_SIZE"] = 8192.0;
    EXPECT_TRUE(compareRuns(before, after, 0.05).environment.empty());
}

TEST(Compare, RelativeDriftBeyondTheThreshold) {
    EXPECT_FALSE(metricDrift("c", "m", 1.0, 1.04, 0.05));
    EXPECT_FALSE(metricDrift("c", "m", 1.0, 1.05, 0.05));  // not beyond
    const auto down = metricDrift("c", "sharpness", 0.9, 0.8, 0.05);
    ASSERT_TRUE(down);
    EXPECT_FALSE(down->absolute);
    EXPECT_NEAR(down->change, -0.1111, 1e-4);
    const auto negative = metricDrift("c", "m", -2.0, -1.0, 0.05);  // relative to |old|
    ASSERT_TRUE(negative);
    EXPECT_DOUBLE_EQ(negative->change, 0.5);
    EXPECT_FALSE(metricDrift("c", "m", 1.0, 1.5, 0.6));  // the threshold is the caller's
}

TEST(Compare, DriftFromZeroIsAbsolute) {
    EXPECT_FALSE(metricDrift("c", "m", 0.0, 0.04, 0.05));
    EXPECT_FALSE(metricDrift("c", "m", 0.0, 0.0, 0.05));
    const auto d = metricDrift("c", "m", 0.0, -0.06, 0.05);
    ASSERT_TRUE(d);
    EXPECT_TRUE(d->absolute);
    EXPECT_DOUBLE_EQ(d->change, -0.06);
}

TEST(Compare, NaNAndInfinity) {
    EXPECT_FALSE(metricDrift("c", "m", kNaN, kNaN, 0.05));
    EXPECT_FALSE(metricDrift("c", "m", kInf, kInf, 0.05));
    for (const auto& [a, b] : std::vector<std::pair<double, double>>{
             {1.0, kNaN}, {kNaN, 1.0}, {0.0, kNaN}, {1.0, kInf}, {kInf, 1.0}, {kInf, -kInf}}) {
        const auto d = metricDrift("c", "m", a, b, 0.05);
        ASSERT_TRUE(d) << a << " -> " << b;
        EXPECT_TRUE(std::isnan(d->change)) << a << " -> " << b;
    }
}

TEST(Compare, DriftsOfCasesInBothRuns) {
    CaseResult before = makeCase("aniso.sharp", "aniso", Status::Pass);
    before.metrics = {{"sharpness", 1.0}, {"steady", 2.0}, {"only_old", 1.0}, {"nan", kNaN}};
    CaseResult after = before;
    after.metrics = {{"sharpness", 0.9}, {"steady", 2.01}, {"only_new", 1.0}, {"nan", kNaN}};
    const Comparison c = compareRuns(runOf({before}), runOf({after}), 0.05);
    ASSERT_EQ(c.drifts.size(), 1u);
    EXPECT_EQ(c.drifts[0].id, "aniso.sharp");
    EXPECT_EQ(c.drifts[0].metric, "sharpness");
    EXPECT_DOUBLE_EQ(c.drifts[0].oldValue, 1.0);
    EXPECT_DOUBLE_EQ(c.drifts[0].newValue, 0.9);
    EXPECT_EQ(c.unchanged, 1u);  // a drift is not a status change
    EXPECT_EQ(compareRuns(runOf({before}), runOf({after}), 0.2).drifts.size(), 0u);
}

TEST(CompareText, CountsLineFirstThenOneLinePerChange) {
    CaseResult sharp = makeCase("aniso.sharp", "aniso", Status::Pass);
    sharp.metrics = {{"sharpness", 1.0}, {"zero", 0}, {"nan", 1}};
    CaseResult sharpAfter = sharp;
    sharpAfter.metrics = {{"sharpness", 0.9}, {"zero", 0.25}, {"nan", kNaN}};
    RunResults before = runOf({makeCase("cubemap.faces.x", "cubemap", Status::Pass),
                               makeCase("aniso.ratio", "aniso", Status::Fail, "ratio 2 != 16"),
                               makeCase("dot3.gone", "dot3", Status::Pass), sharp});
    RunResults after = runOf(
        {makeCase("cubemap.faces.x", "cubemap", Status::Fail, "face +X sampled where -X\nmore"),
         makeCase("aniso.ratio", "aniso", Status::Pass),
         makeCase("stencil.new", "stencil", Status::Skip, "no stencil bits"), sharpAfter});
    after.environment.gl_renderer = "softpipe";
    after.environment.extensions.push_back("GL_ARB_new");

    const std::string text = renderCompareText(compareRuns(before, after, 0.05));
    EXPECT_EQ(text.substr(0, text.find('\n')),
              "compare: 1 regression, 0 quality regressions, 1 fix, 1 new, 1 removed, "
              "0 coverage changes, "
              "0 reclassified, 2 environment differences, 3 metric drifts beyond 5 %; "
              "1 of 4 cases unchanged");
    for (const char* line : {
             "\nregression cubemap.faces.x: pass -> fail: face +X sampled where -X\n",
             "\nfix aniso.ratio: fail -> pass (was: ratio 2 != 16)\n",
             "\nnew stencil.new: skip: no stencil bits\n",
             "\nremoved dot3.gone: pass\n",
             "\nenvironment gl_renderer: llvmpipe (LLVM 15.0.6, 256 bits) -> softpipe\n",
             "\nenvironment extension added: GL_ARB_new\n",
             "\ndrift aniso.sharp sharpness: 1 -> 0.9 (-10.0 %)\n",
             "\ndrift aniso.sharp zero: 0 -> 0.25 (+0.25, absolute: was 0)\n",
             "\ndrift aniso.sharp nan: 1 -> nan\n",
         })
        EXPECT_NE(text.find(line), std::string::npos) << line << "\nin:\n" << text;
    EXPECT_LT(text.find("\nregression "), text.find("\nfix "));
}

TEST(CompareText, DriverStringsCannotReachTheTerminalRaw) {
    RunResults before = runOf({makeCase("x", "a", Status::Pass)});
    RunResults after = runOf({makeCase("x", "a", Status::Fail, "bad \x1b[31mred\x07 \xc2\x9b")});
    after.environment.gl_renderer = "evil\x1b]0;title\x07";
    const std::string text = renderCompareText(compareRuns(before, after, 0.05));
    EXPECT_EQ(text.find('\x1b'), std::string::npos);
    EXPECT_EQ(text.find('\x07'), std::string::npos);
    EXPECT_EQ(text.find("\xc2\x9b"), std::string::npos);
    EXPECT_NE(text.find("bad ?[31mred? ?"), std::string::npos) << text;
}

}  // namespace
}  // namespace glassay::reports
