// Rules in the gate with real cases: a rule newly broken in a case that already fails is an
// unexpected failure once the baseline lists rules, an old case line still covers the case, and
// a run against the one before finds the new rule even then. aniso.state.texture_round_trip
// checks four rules; one fault breaks one of them, another fault two others.
#include <gtest/gtest.h>

#include "glassay_process.hpp"
#include "reports/writers.hpp"

namespace glassay::testing {
namespace {

const std::string kCase = "aniso.state.texture_round_trip";
const std::string kFirst = "aniso-degree-clamped-to-two";  // breaks above_maximum_set_or_clamped
const std::string kBoth =
    kFirst + ",aniso-degree-truncated";  // and set_and_read_back, getiv_rounds

Finished runCase(const std::filesystem::path& out, const std::vector<std::string>& extra,
                 const std::string& faults) {
    std::vector<std::string> args = {"run",   "--out", out.string(), "--filter", kCase,
                                     "--api", "gl",    "--retries",  "0"};
    args.insert(args.end(), extra.begin(), extra.end());
    return runGlassay(args, withFaults(faults));
}

nlohmann::json theCase(const std::filesystem::path& dir) {
    return findCase(readJson(dir / "results.json"), kCase);
}

std::string ruleStatus(const nlohmann::json& c, const std::string& rule) {
    for (const auto& r : c["rules"])
        if (r["name"] == rule) return r["status"];
    return "absent";
}

TEST(GateRules, ANewlyFailingRuleOfAFailingCaseIsUnexpectedUnlessOnlyItsCaseIsListed) {
    const auto dir = freshDir("gate-rules");
    const Finished first = runCase(dir / "first", {}, kFirst);
    ASSERT_EQ(first.exitCode, 1) << first.out << first.err;
    const std::string failures = readText(dir / "first/failures.txt");
    EXPECT_NE(failures.find(kCase + ",Fail\n" + kCase + "@above_maximum_set_or_clamped,Fail\n"),
              std::string::npos)
        << failures;
    const std::string baseline = (dir / "first/failures.txt").string();

    // The same fault against its own failures.txt: everything as listed.
    EXPECT_EQ(runCase(dir / "same", {"--baseline", baseline}, kFirst).exitCode, 0);

    // One more fault in the same case: two rules fail that the baseline does not list.
    const Finished more = runCase(dir / "more", {"--baseline", baseline}, kBoth);
    EXPECT_EQ(more.exitCode, 1) << more.out;
    const nlohmann::json c = theCase(dir / "more");
    EXPECT_EQ(c["status"], "fail");
    EXPECT_EQ(c["attempts"][0]["status"], "fail");
    EXPECT_EQ(ruleStatus(c, "above_maximum_set_or_clamped"), "expected_fail");
    EXPECT_EQ(ruleStatus(c, "set_and_read_back"), "fail");
    EXPECT_EQ(ruleStatus(c, "getiv_rounds"), "fail");
    const std::string message = c["message"];
    EXPECT_EQ(message.rfind("fails the gate: rule " + kCase + "@", 0), 0u) << message;
    EXPECT_NE(message.find("lists the case as Fail, but not " + kCase + "@"), std::string::npos)
        << message;
    const std::string csv = readText(dir / "more/failures.csv");
    EXPECT_NE(csv.find(kCase + "@set_and_read_back,Fail\n"), std::string::npos) << csv;
    EXPECT_EQ(csv.find(kCase + "@above_maximum_set_or_clamped,"), std::string::npos) << csv;

    // A baseline written before rules were rows names the case alone: it covers every rule.
    const auto old = dir / "old-fails.txt";
    reports::writeFileAtomically(old, kCase + ",Fail\n");
    const Finished covered = runCase(dir / "covered", {"--baseline", old.string()}, kBoth);
    EXPECT_EQ(covered.exitCode, 0) << covered.out;
    EXPECT_EQ(theCase(dir / "covered")["status"], "expected_fail");
    EXPECT_EQ(ruleStatus(theCase(dir / "covered"), "getiv_rounds"), "expected_fail");
    const std::string adopted = readText(dir / "covered/failures.txt");
    EXPECT_NE(adopted.find(kCase + "@getiv_rounds,Fail\n"), std::string::npos) << adopted;

    // ... and a run against the earlier one still finds the rules that passed there.
    const Finished against =
        runCase(dir / "against",
                {"--baseline", old.string(), "--against", (dir / "first").string()}, kBoth);
    EXPECT_EQ(against.exitCode, 1) << against.out;
    const nlohmann::json a = theCase(dir / "against");
    EXPECT_EQ(ruleStatus(a, "getiv_rounds"), "fail");
    EXPECT_EQ(ruleStatus(a, "above_maximum_set_or_clamped"), "expected_fail");

    // compare sees the rule that got worse though the case failed in both runs.
    const Finished cmp = runGlassay({"compare", (dir / "first").string(), (dir / "more").string()});
    EXPECT_EQ(cmp.exitCode, 1) << cmp.out;
    EXPECT_NE(cmp.out.find("regression " + kCase + "@getiv_rounds: pass -> fail"),
              std::string::npos)
        << cmp.out;
}

}  // namespace
}  // namespace glassay::testing
