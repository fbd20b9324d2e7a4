// gtest mode's pieces that need no process: GoogleTest's filter syntax, the flags taken off the
// command line, message lines that must not read as status lines, and the timeout retry rule.
#include <gtest/gtest.h>

#include "harness/cli/gtest_filter.hpp"
#include "harness/cli/gtest_mode.hpp"
#include "harness/cli/gtest_printer.hpp"
#include "harness/gate/judge.hpp"

namespace glassay::cli {
namespace {

TEST(GtestFilter, GlobsWithStarAndQuestionMark) {
    EXPECT_TRUE(gtestGlobMatches("cubemap.*", "cubemap.explicit.faces_16"));
    EXPECT_TRUE(gtestGlobMatches("*.faces_1?", "cubemap.explicit.faces_16"));
    EXPECT_FALSE(gtestGlobMatches("*.faces_1?", "cubemap.explicit.faces_1"));
    EXPECT_TRUE(gtestGlobMatches("*", ""));
    EXPECT_TRUE(gtestGlobMatches("a*b*c", "axxbyyc"));
    EXPECT_FALSE(gtestGlobMatches("a*b*c", "axxbyy"));
    // Dots are literal, as in GoogleTest.
    EXPECT_FALSE(gtestGlobMatches("cubemap.x", "cubemapax"));
}

TEST(GtestFilter, ColonListsAndANegativeSection) {
    const GtestFilter f("cubemap.*:aniso.limits.*-*.faces_16:aniso.limits.initial_value");
    EXPECT_TRUE(f.matches("cubemap.explicit.faces_32"));
    EXPECT_FALSE(f.matches("cubemap.explicit.faces_16"));
    EXPECT_TRUE(f.matches("aniso.limits.max_anisotropy_ext"));
    EXPECT_FALSE(f.matches("aniso.limits.initial_value"));
    EXPECT_FALSE(f.matches("stencil.volume.zpass"));
    // Only negative patterns: everything else.
    const GtestFilter neg("-stencil.*");
    EXPECT_TRUE(neg.matches("cubemap.explicit.faces_16"));
    EXPECT_FALSE(neg.matches("stencil.volume.zpass"));
    // deqp-runner's form: exact names.
    const GtestFilter names("a.b.c:a.b.d");
    EXPECT_TRUE(names.matches("a.b.d"));
    EXPECT_FALSE(names.matches("a.b.e"));
}

TEST(GtestFlags, AreTakenOffTheCommandLine) {
    std::vector<std::string> args = {"glassay", "--backend", "egl", "--gtest_filter=a.*",
                                     "--gtest_list_tests"};
    const auto request = takeGtestFlags(args);
    ASSERT_TRUE(request);
    EXPECT_TRUE(request->listTests);
    EXPECT_EQ(request->filter, "a.*");
    EXPECT_EQ(args, (std::vector<std::string>{"glassay", "--backend", "egl"}));
    std::vector<std::string> none = {"glassay", "run"};
    EXPECT_FALSE(takeGtestFlags(none));
}

TEST(GtestFlags, AnUnknownOneIsAUsageError) {
    std::vector<std::string> args = {"glassay", "--gtest_repeat=2"};
    EXPECT_THROW(takeGtestFlags(args), runner::UsageError);
    std::vector<std::string> bare = {"glassay", "--gtest_filter"};
    EXPECT_THROW(takeGtestFlags(bare), runner::UsageError);
}

TEST(GtestPrinter, MessageLinesNeverReadAsStatusLines) {
    EXPECT_EQ(defusedMessageLine("expected 0.5 got 0.25"), "expected 0.5 got 0.25");
    EXPECT_EQ(defusedMessageLine("texel [0.25] out of range"), "texel (0.25) out of range");
    EXPECT_EQ(defusedMessageLine("[ RUN      ] x"), "( RUN      ) x");
    // Two words in the brackets: not deqp-runner's status shape, left alone.
    EXPECT_EQ(defusedMessageLine("interval [0.5, 0.75] holds"), "interval [0.5, 0.75] holds");
    EXPECT_EQ(gtestSuiteOf("cubemap.explicit.faces_16"), "cubemap.explicit");
}

reports::CaseResult outcome(reports::Status s) {
    reports::CaseResult r;
    r.id = "aniso.limits.initial_value";
    r.status = s;
    return r;
}

TEST(TimeoutRetries, ATimeoutIsRetriedOnceAndNotAtAllOnceTheDriverIsWedged) {
    using reports::Status;
    gate::GateSetup g;
    g.retries = 2;
    EXPECT_TRUE(gate::wantsRetry(g, {outcome(Status::Timeout)}));
    EXPECT_FALSE(gate::wantsRetry(g, {outcome(Status::Timeout), outcome(Status::Timeout)}));
    EXPECT_FALSE(gate::wantsRetry(g, {outcome(Status::Timeout)}, false));
    // Other failures keep every retry.
    EXPECT_TRUE(gate::wantsRetry(g, {outcome(Status::Crash), outcome(Status::Crash)}, false));
    g.retries = 0;
    EXPECT_FALSE(gate::wantsRetry(g, {outcome(Status::Timeout)}));
}

}  // namespace
}  // namespace glassay::cli
