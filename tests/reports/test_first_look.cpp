// The sentence at the top of index.html that says what to look at first: crashes before other
// failures, failures before flakes, flakes before warnings, and a plain "everything passes"; the
// page links the case it names.
#include <gtest/gtest.h>

#include <string>

#include "reports/gate_text.hpp"
#include "reports/writers.hpp"
#include "sample_results.hpp"

namespace glassay::reports {
namespace {

using testing::makeCase;
using testing::runOf;

TEST(FirstLook, CrashesComeFirstAndCountTheOtherFailures) {
    const FirstLook look = firstLook(runOf(
        {makeCase("a.pass", "a", Status::Pass), makeCase("a.fail", "a", Status::Fail, "off by 3"),
         makeCase("b.crash", "b", Status::Crash, "SIGSEGV in glDrawArrays\nbacktrace"),
         makeCase("b.slow", "b", Status::Timeout, "over 10 s")}));
    EXPECT_EQ(look.text(),
              "2 cases crashed or timed out (and 1 other unexpected failure): start with "
              "b.crash, crash (SIGSEGV in glDrawArrays).");
    EXPECT_EQ(look.caseId, "b.crash");
    EXPECT_EQ(look.status, Status::Crash);
}

TEST(FirstLook, UnexpectedFailuresNameTheFirstAndItsMessage) {
    const FirstLook look = firstLook(runOf(
        {makeCase("a.pass", "a", Status::Pass),
         makeCase("cubemap.edge_filter.repeat", "cubemap", Status::Fail,
                  "LINEAR, REPEAT: 31322 of 65536 pixels lie outside (first at 0,0, face +X)"),
         makeCase("b.fail", "b", Status::Fail, "other"), makeCase("c.warn", "c", Status::Warn)}));
    EXPECT_EQ(look.text(),
              "2 unexpected failures: start with cubemap.edge_filter.repeat (LINEAR, REPEAT: 31322 "
              "of 65536 pixels lie outside (first at 0,0, face +X)).");
    EXPECT_EQ(look.status, Status::Fail);
}

TEST(FirstLook, AnUnexpectedPassSaysWhatToDo) {
    const FirstLook look =
        firstLook(runOf({makeCase("a.fixed", "a", Status::UnexpectedPass, "all good")}));
    EXPECT_EQ(look.text(),
              "1 unexpected failure: start with a.fixed, which passed although the baseline lists "
              "it: remove its line.");
}

TEST(FirstLook, FlakesBeforeWarnings) {
    const FirstLook look = firstLook(runOf({makeCase("a.warn", "a", Status::Warn, "soft"),
                                            makeCase("a.flaky", "a", Status::Flake, "off once"),
                                            makeCase("a.expected", "a", Status::ExpectedFail)}));
    EXPECT_EQ(look.text(), "The gate passes, but 1 case is flaky: start with a.flaky (off once).");
}

TEST(FirstLook, WarningsWhenEverythingElsePassesOrMatchesItsBaseline) {
    const FirstLook look = firstLook(runOf(
        {makeCase("a.pass", "a", Status::Pass), makeCase("a.expected", "a", Status::ExpectedFail),
         makeCase("a.skip", "a", Status::Skip, "no extension"),
         makeCase("aniso.quality", "aniso", Status::Warn, "3 quality bars missed"),
         makeCase("aniso.other", "aniso", Status::Warn, "1 quality bar missed")}));
    EXPECT_EQ(look.text(),
              "Everything passes or matches its baseline (1 skipped); 2 warnings: start with "
              "aniso.quality (3 quality bars missed).");
    EXPECT_EQ(look.status, Status::Warn);
}

TEST(FirstLook, AllPassingAllSkippedAndEmpty) {
    EXPECT_EQ(firstLook(runOf({makeCase("a.pass", "a", Status::Pass)})).text(),
              "Everything passes or matches its baseline: nothing to look at first.");
    const FirstLook look = firstLook(runOf({makeCase("a.skip", "a", Status::Skip, "no context"),
                                            makeCase("b.skip", "b", Status::Skip)}));
    EXPECT_EQ(look.text(), "Nothing ran: 2 cases were skipped, e.g. a.skip (no context).");
    EXPECT_EQ(firstLook(runOf({})).text(), "No cases were run.");
}

TEST(FirstLook, LongMessagesAreCutAtACharacterBoundary) {
    const std::string message = std::string(139, 'x') + "\xc3\xa9" + std::string(50, 'y');
    const std::string text =
        firstLook(runOf({makeCase("a.fail", "a", Status::Fail, message)})).text();
    EXPECT_NE(text.find(std::string(139, 'x') + "...)."), std::string::npos) << text;
}

TEST(FirstLook, IsTheFirstThingOnThePageAndLinksTheCase) {
    RunResults r = runOf({makeCase("a.pass", "a", Status::Pass),
                          makeCase("a.fail", "a", Status::Fail, "<b>off</b>")});
    const std::string html = renderHtml(r, "/nonexistent");
    const auto look = html.find("<p class=\"first-look status-fail\" id=\"first-look\">");
    ASSERT_NE(look, std::string::npos);
    EXPECT_LT(look, html.find("id=\"gate\""));
    // The failing case is first in report order: case-0. Its message stays text.
    EXPECT_NE(html.find("1 unexpected failure: start with <a href=\"#case-0\">a.fail</a> "
                        "(&lt;b&gt;off&lt;/b&gt;).</p>"),
              std::string::npos);
}

}  // namespace
}  // namespace glassay::reports
