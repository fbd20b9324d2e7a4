// The gate's reading of rules ("case@rule" rows) and of quality against an earlier run.
#include <gtest/gtest.h>

#include "harness/gate/judge.hpp"
#include "harness/gate/lists.hpp"

namespace glassay::gate {
namespace {

using reports::Better;
using reports::Status;

constexpr const char* kId = "aniso.quality.sharpness_vs_ideal";

// A case that ended `own` with rules named and ended as given.
reports::CaseResult withRules(Status own, std::vector<std::pair<std::string, Status>> rules) {
    reports::CaseResult r;
    r.id = kId;
    r.status = own;
    for (auto& [name, s] : rules) r.rules.push_back({name, s, name + " message", {}, {}});
    return r;
}

const reports::RuleResult& rule(const reports::CaseResult& r, const std::string& name) {
    return *reports::findRule(r, name);
}

TEST(RulesGate, AnOldCaseLineCoversItsFailingRules) {
    GateSetup g;
    g.baseline = Baseline::parse(std::string(kId) + ",Fail\n", "fails.txt");
    const auto r = judge(g, {withRules(Status::Fail, {{"a", Status::Fail}, {"b", Status::Pass}})});
    EXPECT_EQ(r.status, Status::ExpectedFail);
    EXPECT_EQ(rule(r, "a").status, Status::ExpectedFail);
    EXPECT_NE(rule(r, "a").gate.find("covered by the case's line at fails.txt:1"),
              std::string::npos);
    EXPECT_EQ(rule(r, "b").status, Status::Pass);
}

TEST(RulesGate, ANewlyFailingRuleOfAnExpectedCaseFailsTheGate) {
    GateSetup g;
    g.baseline = Baseline::parse(std::string(kId) + ",Fail\n" + kId + "@a,Fail\n", "fails.txt");
    const auto r = judge(g, {withRules(Status::Fail, {{"a", Status::Fail}, {"b", Status::Fail}})});
    EXPECT_EQ(r.status, Status::Fail);
    EXPECT_EQ(rule(r, "a").status, Status::ExpectedFail);
    EXPECT_EQ(rule(r, "b").status, Status::Fail);
    EXPECT_EQ(r.message.substr(0, r.message.find('\n')),
              std::string("fails the gate: rule ") + kId +
                  "@b unexpected fail; fails.txt:1 lists the case as Fail, but not " + kId + "@b");
    EXPECT_TRUE(wantsRetry(g, {withRules(Status::Fail, {{"b", Status::Fail}})}));
}

TEST(RulesGate, AListedRuleThatPassesMustLeaveTheBaseline) {
    GateSetup g;
    g.baseline = Baseline::parse(std::string(kId) + ",Fail\n" + kId + "@a,Fail\n", "fails.txt");
    const auto r = judge(g, {withRules(Status::Fail, {{"a", Status::Pass}, {"b", Status::Fail}})});
    EXPECT_EQ(rule(r, "a").status, Status::UnexpectedPass);
    EXPECT_EQ(r.status, Status::Fail);
    EXPECT_NE(rule(r, "a").gate.find("remove that line"), std::string::npos);
}

TEST(RulesGate, WithoutABaselineAFailingRuleIsUnexpected) {
    const auto r = judge({}, {withRules(Status::Fail, {{"a", Status::Fail}})});
    EXPECT_EQ(r.status, Status::Fail);
    EXPECT_EQ(rule(r, "a").status, Status::Fail);
    EXPECT_EQ(rule(r, "a").gate, "fails the gate: unexpected fail");
}

TEST(RulesGate, RuleLinesAreCheckedAndStaleByTheirCase) {
    EXPECT_THROW(Baseline::parse("a.b.c@Bad-Name,Fail\n", "f.txt"), InputError);
    EXPECT_THROW(Baseline::parse("@x,Fail\n", "f.txt"), InputError);
    GateSetup g;
    g.baseline = Baseline::parse("a.b.c@x,Fail\nd.e.f@y,Fail\n", "f.txt");
    EXPECT_TRUE(g.baseline->listsRulesOf("a.b.c"));
    EXPECT_FALSE(g.baseline->listsRulesOf("a.b"));
    EXPECT_EQ(staleEntries(g, {"a.b.c"}), std::vector<std::string>{"f.txt:2 d.e.f@y"});
}

// A warning case whose rule `error` declares rms (lower is better, band 1).
reports::CaseResult warnWithRms(double rms) {
    reports::CaseResult r = withRules(Status::Warn, {{"error", Status::Warn}});
    r.metrics["rms"] = rms;
    r.metrics["render_ms"] = rms * 100;
    r.quality["rms"] = {"error", Better::Lower, 1.0};
    return r;
}

GateSetup against(const reports::CaseResult& old) {
    GateSetup g;
    g.against = Against{"old-run", {{old.id, old}}};
    return g;
}

TEST(RulesGate, AQualityMetricWorseBeyondItsBandFailsItsRule) {
    const GateSetup g = against(warnWithRms(0.47));
    const auto r = judge(g, {warnWithRms(8.4)});
    EXPECT_EQ(r.status, Status::Fail);
    EXPECT_EQ(rule(r, "error").status, Status::Fail);
    ASSERT_EQ(r.regressions.size(), 1u);
    EXPECT_EQ(r.regressions[0].describe(), "rms 8.4, was 0.47 (lower is better; noise band 1)");
    EXPECT_EQ(r.message.substr(0, r.message.find('\n')),
              std::string("fails the gate: ") + kId +
                  "@error worse than old-run: rms 8.4, was 0.47 (lower is better; noise band 1)");
    // Not a baseline line: the rule warned in its own run.
    const std::string txt = failuresTxt({{}, {r}});
    EXPECT_EQ(txt.find(std::string(kId) + ","), std::string::npos) << txt;
    EXPECT_NE(txt.find("# Worse than the earlier run"), std::string::npos);
}

TEST(RulesGate, WithinTheBandOrBetterIsNoRegression) {
    const GateSetup g = against(warnWithRms(0.47));
    EXPECT_EQ(judge(g, {warnWithRms(1.2)}).status, Status::Warn);
    EXPECT_EQ(judge(g, {warnWithRms(0.1)}).status, Status::Warn);
    reports::CaseResult higher = warnWithRms(0.5);
    higher.quality["rms"].better = Better::Higher;
    EXPECT_EQ(judge(against(warnWithRms(2.0)), {higher}).status, Status::Fail);
}

TEST(RulesGate, ACoveredRuleThatPassedInTheEarlierRunIsNew) {
    GateSetup g = against(withRules(Status::Fail, {{"a", Status::Fail}, {"b", Status::Pass}}));
    g.baseline = Baseline::parse(std::string(kId) + ",Fail\n", "fails.txt");
    const auto r = judge(g, {withRules(Status::Fail, {{"a", Status::Fail}, {"b", Status::Fail}})});
    EXPECT_EQ(rule(r, "a").status, Status::ExpectedFail);
    EXPECT_EQ(rule(r, "b").status, Status::Fail);
    EXPECT_EQ(r.status, Status::Fail);
    EXPECT_NE(rule(r, "b").gate.find("failed, where old-run passed it"), std::string::npos);
}

TEST(RulesGate, FailuresTxtListsTheRulesThatFailedAfterTheirCase) {
    GateSetup g;
    g.baseline = Baseline::parse(std::string(kId) + ",Fail\n", "fails.txt");
    reports::RunResults run;
    run.cases.push_back(
        judge(g, {withRules(Status::Fail, {{"a", Status::Fail}, {"b", Status::Pass}})}));
    const std::string txt = failuresTxt(run);
    const std::string id(kId);
    EXPECT_NE(txt.find("# Expected failures the baseline already lists:\n" + id + ",Fail\n" + id +
                       "@a,Fail\n"),
              std::string::npos)
        << txt;
    EXPECT_EQ(txt.find("@b"), std::string::npos);
}

}  // namespace
}  // namespace glassay::gate
