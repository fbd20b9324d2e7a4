// results.csv and failures.csv as deqp-runner writes them: sorted, its status names.
#include <gtest/gtest.h>

#include "reports/deqp_csv.hpp"

namespace glassay::reports {
namespace {

CaseResult result(const std::string& id, Status s, double seconds = 0.25) {
    CaseResult c;
    c.id = id;
    c.status = s;
    c.duration_s = seconds;
    return c;
}

TEST(DeqpCsv, EveryStatusHasDeqpRunnersName) {
    const std::pair<Status, const char*> expected[] = {
        {Status::Pass, "Pass"},
        {Status::Fail, "Fail"},
        {Status::Warn, "Warn"},
        {Status::Skip, "Skip"},
        {Status::Crash, "Crash"},
        {Status::Timeout, "Timeout"},
        {Status::ExpectedFail, "ExpectedFail"},
        {Status::UnexpectedPass, "UnexpectedImprovement(Pass)"},
        {Status::KnownFlake, "KnownFlake"},
        {Status::Flake, "Flake"},
    };
    ASSERT_EQ(std::size(expected), std::size(kAllStatuses));
    for (const auto& [status, name] : expected)
        EXPECT_EQ(deqpStatusName(result("a.b", status)), name);
    CaseResult warned = result("a.b", Status::UnexpectedPass);
    warned.attempts = {{Status::Warn, "", 0}};
    EXPECT_EQ(deqpStatusName(warned), "UnexpectedImprovement(Warn)");
}

TEST(DeqpCsv, SortedByNameAndFailuresAreWhatFailsTheGate) {
    RunResults run;
    run.cases = {result("stencil.b.z", Status::Fail, 1.5), result("cubemap.a.y", Status::Pass),
                 result("cubemap.a.x", Status::ExpectedFail), result("aniso.q.r", Status::Flake),
                 result("dot3.c.d", Status::Timeout, 5)};
    EXPECT_EQ(deqpResultsCsv(run),
              "aniso.q.r,Flake,0.250\n"
              "cubemap.a.x,ExpectedFail,0.250\n"
              "cubemap.a.y,Pass,0.250\n"
              "dot3.c.d,Timeout,5.000\n"
              "stencil.b.z,Fail,1.500\n");
    EXPECT_EQ(deqpFailuresCsv(run), "dot3.c.d,Timeout\nstencil.b.z,Fail\n");
}

}  // namespace
}  // namespace glassay::reports
