#include <gtest/gtest.h>

#include "harness/gate/judge.hpp"
#include "harness/gate/lists.hpp"
#include "harness/gate/shard.hpp"

namespace glassay::gate {
namespace {

using reports::Status;

reports::CaseResult outcome(Status s, const std::string& id = "cubemap.a.b") {
    reports::CaseResult r;
    r.id = id;
    r.status = s;
    return r;
}

TEST(Baseline, ParsesMesaLinesCommentsAndBlanks) {
    const Baseline b = Baseline::parse(
        "# known\n\ncubemap.a.b,Fail\n  stencil.x.y , Crash \naniso.p.q,Timeout\n"
        "dot3.w.w,Warn\n",
        "fails.txt");
    ASSERT_EQ(b.entries().size(), 4u);
    EXPECT_EQ(b.find("stencil.x.y")->expected, Status::Crash);
    EXPECT_EQ(b.find("stencil.x.y")->where.text(), "fails.txt:4");
    EXPECT_EQ(b.find("dot3.w.w")->expected, Status::Warn);
    EXPECT_EQ(b.find("nope.a.b"), nullptr);
}

TEST(Baseline, MalformedLinesNameFileLineAndProblem) {
    auto message = [](const std::string& text) {
        try {
            Baseline::parse(text, "f.txt");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message("a.b.c Fail\n"),
              "f.txt:1: expected 'case-id,Fail|Crash|Timeout|Warn': 'a.b.c Fail'");
    EXPECT_NE(message("a.b.c,Pass\n").find("unknown expectation 'Pass'"), std::string::npos);
    EXPECT_NE(message(",Fail\n").find("no case id"), std::string::npos);
    EXPECT_NE(message("a.b.c,Fail\na.b.c,Crash\n").find("f.txt:2: case listed again"),
              std::string::npos);
}

TEST(Patterns, MatchAnywhereUnlessAnchoredAndRejectBadRegexes) {
    const PatternList p = PatternList::parse("limits\n^stencil\\.zfail\\.", "skips.txt");
    EXPECT_NE(p.match("cubemap.limits.x"), nullptr);
    EXPECT_NE(p.match("stencil.zfail.caps"), nullptr);
    EXPECT_EQ(p.match("aniso.stencil.zfail.x"), nullptr);
    EXPECT_EQ(p.match("cubemap.faces.x"), nullptr);
    EXPECT_THROW(PatternList::parse("a(\n", "x"), InputError);
}

TEST(Judge, TheBaselineDecidesExpectedAndUnexpected) {
    GateSetup g;
    g.baseline = Baseline::parse("cubemap.a.b,Fail\n", "f.txt");
    EXPECT_EQ(judge(g, {outcome(Status::Fail)}).status, Status::ExpectedFail);
    EXPECT_EQ(judge(g, {outcome(Status::Pass)}).status, Status::UnexpectedPass);
    EXPECT_EQ(judge(g, {outcome(Status::Warn)}).status, Status::UnexpectedPass);
    // Listed as Fail but crashed: a different failure, unexpected, and retried.
    EXPECT_EQ(judge(g, {outcome(Status::Crash)}).status, Status::Crash);
    EXPECT_TRUE(wantsRetry(g, {outcome(Status::Crash)}));
    EXPECT_FALSE(wantsRetry(g, {outcome(Status::Fail)}));
    EXPECT_EQ(judge(g, {outcome(Status::Fail)}).baseline, "Fail (f.txt:1)");
}

TEST(Judge, RetriesStopAtTheFirstPassAndMakeAFlake) {
    GateSetup g;
    g.retries = 2;
    EXPECT_TRUE(wantsRetry(g, {outcome(Status::Fail)}));
    EXPECT_TRUE(wantsRetry(g, {outcome(Status::Fail), outcome(Status::Fail)}));
    EXPECT_FALSE(
        wantsRetry(g, {outcome(Status::Fail), outcome(Status::Fail), outcome(Status::Fail)}));
    EXPECT_FALSE(wantsRetry(g, {outcome(Status::Fail), outcome(Status::Pass)}));
    const auto flake = judge(g, {outcome(Status::Timeout), outcome(Status::Pass)});
    EXPECT_EQ(flake.status, Status::Flake);
    EXPECT_EQ(flake.attempts.size(), 2u);
    EXPECT_EQ(
        judge(g, {outcome(Status::Fail), outcome(Status::Fail), outcome(Status::Fail)}).status,
        Status::Fail);
    g.retries = 0;
    EXPECT_FALSE(wantsRetry(g, {outcome(Status::Fail)}));
}

TEST(Judge, FlakesPatternsMakeKnownFlakesWithoutRetry) {
    GateSetup g;
    g.flakes = PatternList::parse("cubemap\\.a\n", "flakes.txt");
    EXPECT_FALSE(wantsRetry(g, {outcome(Status::Crash)}));
    EXPECT_EQ(judge(g, {outcome(Status::Crash)}).status, Status::KnownFlake);
    EXPECT_EQ(judge(g, {outcome(Status::Pass)}).status, Status::Pass);
}

TEST(FailuresTxt, KeepsExpectedAddsNewAndDropsFixed) {
    GateSetup g;
    g.baseline = Baseline::parse("cubemap.a.b,Fail\nstencil.c.d,Crash\n", "f.txt");
    reports::RunResults run;
    run.cases = {judge(g, {outcome(Status::Fail, "cubemap.a.b")}),
                 judge(g, {outcome(Status::Pass, "stencil.c.d")}),
                 judge(g, {outcome(Status::Timeout, "aniso.e.f")}),
                 judge(g, {outcome(Status::Pass, "dot3.g.h")})};
    const std::string text = failuresTxt(run);
    const Baseline adopted = Baseline::parse(text, "failures.txt");
    ASSERT_EQ(adopted.entries().size(), 2u) << text;
    EXPECT_EQ(adopted.find("cubemap.a.b")->expected, Status::Fail);
    EXPECT_EQ(adopted.find("aniso.e.f")->expected, Status::Timeout);
    EXPECT_EQ(adopted.find("stencil.c.d"), nullptr);
}

TEST(Shard, InterleavesAndValidates) {
    const std::vector<int> all = {0, 1, 2, 3, 4};
    EXPECT_EQ(parseShard("1/2", "x").pick(all), (std::vector<int>{0, 2, 4}));
    EXPECT_EQ(parseShard("2/2", "x").pick(all), (std::vector<int>{1, 3}));
    EXPECT_THROW(parseShard("0/2", "x"), InputError);
    EXPECT_THROW(parseShard("3/2", "x"), InputError);
    EXPECT_THROW(parseShard("1-2", "x"), InputError);
}

}  // namespace
}  // namespace glassay::gate
