// The CI gate: baselines, unexpected passes, flakes, skips, shards and merge, with real cases
// and the fault injector.
#include <gtest/gtest.h>

#include "glassay_process.hpp"
#include "reports/writers.hpp"

namespace glassay::testing {
namespace {

const std::string kCrashing = "cubemap.limits.faces_must_be_square";

std::filesystem::path writeFile(const std::filesystem::path& dir, const std::string& name,
                                const std::string& text) {
    reports::writeFileAtomically(dir / name, text);
    return dir / name;
}

nlohmann::json casesWithoutTimes(const std::filesystem::path& dir) {
    nlohmann::json cases = readJson(dir / "results.json")["cases"];
    for (auto& c : cases) {
        c.erase("duration_s");
        c.erase("timing");
        for (auto& a : c["attempts"]) a.erase("duration_s");
    }
    return cases;
}

TEST(Gate, AFaultFailsTheGateItsFailuresPassItAndWithoutTheFaultTheyAreUnexpectedPasses) {
    const auto first = freshDir("gate-first"), second = freshDir("gate-second"),
               fixed = freshDir("gate-fixed");
    const std::vector<std::string> cubemap = {"--filter", "cubemap.limits.*", "--retries", "1"};
    auto run = [&](const std::filesystem::path& out, std::vector<std::string> extra,
                   const Env& env) {
        std::vector<std::string> args = {"run", "--out", out.string()};
        args.insert(args.end(), cubemap.begin(), cubemap.end());
        args.insert(args.end(), extra.begin(), extra.end());
        return runGlassay(args, env);
    };
    const Env fault = withFaults("crash-cube-face-upload");

    const Finished f1 = run(first, {}, fault);
    EXPECT_EQ(f1.exitCode, 1) << f1.out;
    const std::string failures = readText(first / "failures.txt");
    EXPECT_NE(failures.find(kCrashing + ",Crash\n"), std::string::npos) << failures;
    const auto c1 = findCase(readJson(first / "results.json"), kCrashing);
    EXPECT_EQ(c1["status"], "crash");
    EXPECT_EQ(c1["attempts"].size(), 2u) << "an unexpected failure is retried once";

    const std::string baseline = (first / "failures.txt").string();
    const Finished f2 = run(second, {"--baseline", baseline}, fault);
    EXPECT_EQ(f2.exitCode, 0) << f2.out;
    const auto c2 = findCase(readJson(second / "results.json"), kCrashing);
    EXPECT_EQ(c2["status"], "expected_fail");
    EXPECT_EQ(c2["attempts"].size(), 1u) << "an expected failure is not retried";
    EXPECT_NE(std::string(c2["baseline"]).find("Crash"), std::string::npos);

    const Finished f3 = run(fixed, {"--baseline", baseline}, {});
    EXPECT_EQ(f3.exitCode, 1) << f3.out;
    const auto c3 = findCase(readJson(fixed / "results.json"), kCrashing);
    EXPECT_EQ(c3["status"], "unexpected_pass");
    EXPECT_NE(std::string(c3["gate"]).find("remove that line"), std::string::npos);
    EXPECT_EQ(std::string(c3["message"]).rfind("fails the gate", 0), 0u) << c3["message"];
    EXPECT_NE(std::string(c3["message"]).find("remove that line"), std::string::npos);
    EXPECT_EQ(readText(fixed / "failures.txt").find(kCrashing + ",Crash\n"), std::string::npos);
}

TEST(Gate, AFaultThatStrikesEveryOtherRunIsAFlake) {
    const auto dir = freshDir("gate-flake");
    Env env = withFaults("flaky-cube-face-upload");
    env.push_back({"GLASSAY_FAULT_STATE", (dir / "fault-counter").string()});
    const Finished f =
        runGlassay({"run", "--out", (dir / "report").string(), "--filter", kCrashing}, env);
    EXPECT_EQ(f.exitCode, 0) << f.out << f.err;
    const auto c = findCase(readJson(dir / "report/results.json"), kCrashing);
    EXPECT_EQ(c["status"], "flake");
    ASSERT_EQ(c["attempts"].size(), 2u);
    EXPECT_EQ(c["attempts"][0]["status"], "crash");
    EXPECT_EQ(c["attempts"][1]["status"], "pass");
}

TEST(Gate, AFailureListedAsFlakyIsAKnownFlake) {
    const auto dir = freshDir("gate-known-flake");
    const auto flakes = writeFile(dir, "flakes.txt", "# flaky on this driver\nfaces_must_be\n");
    const Finished f = runGlassay({"run", "--out", (dir / "report").string(), "--filter", kCrashing,
                                   "--flakes", flakes.string()},
                                  withFaults("crash-cube-face-upload"));
    EXPECT_EQ(f.exitCode, 0) << f.out;
    const auto c = findCase(readJson(dir / "report/results.json"), kCrashing);
    EXPECT_EQ(c["status"], "known_flake");
    EXPECT_EQ(c["attempts"].size(), 1u);
}

TEST(Gate, SkippedCasesAreNotRunAndSayWhy) {
    const auto dir = freshDir("gate-skips");
    const auto skips = writeFile(dir, "skips.txt", "^cubemap\\.limits\\.faces_\n");
    const Finished f = runGlassay({"run", "--out", (dir / "report").string(), "--filter",
                                   "cubemap.limits.*", "--skips", skips.string()},
                                  withFaults("crash-cube-face-upload"));
    EXPECT_EQ(f.exitCode, 0) << f.out;
    const auto c = findCase(readJson(dir / "report/results.json"), kCrashing);
    EXPECT_EQ(c["status"], "skip");
    EXPECT_NE(std::string(c["message"]).find("skips.txt:1"), std::string::npos) << c["message"];
}

// The *.limits.* cases of every feature: quick, and the same on every Mesa driver here.
std::vector<std::string> limitsRun(const std::filesystem::path& out,
                                   const std::vector<std::string>& more = {}) {
    std::vector<std::string> args = {"run", "--out", out.string(), "--filter", "*.limits.*"};
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

TEST(Gate, ShardsMergeIntoExactlyTheFullRun) {
    const auto full = freshDir("shard-full"), one = freshDir("shard-1"), two = freshDir("shard-2"),
               merged = freshDir("shard-merged");
    ASSERT_EQ(runGlassay(limitsRun(full)).exitCode, 0);
    ASSERT_EQ(runGlassay(limitsRun(one, {"--shard", "1/2"})).exitCode, 0);
    // GitLab's parallel: variables choose the shard when --shard is absent.
    ASSERT_EQ(runGlassay(limitsRun(two), {{"CI_NODE_INDEX", "2"}, {"CI_NODE_TOTAL", "2"}}).exitCode,
              0);
    const auto n1 = readJson(one / "results.json")["cases"].size();
    const auto n2 = readJson(two / "results.json")["cases"].size();
    EXPECT_GT(n1, 0u);
    EXPECT_GT(n2, 0u);
    const Finished m = runGlassay({"merge", one.string(), two.string(), "--out", merged.string()});
    ASSERT_EQ(m.exitCode, 0) << m.err;
    EXPECT_EQ(casesWithoutTimes(merged).dump(1), casesWithoutTimes(full).dump(1));
    EXPECT_EQ(readJson(merged / "results.json")["environment"]["shards"].size(), 2u);
    EXPECT_TRUE(std::filesystem::exists(merged / "index.html"));
    EXPECT_TRUE(std::filesystem::exists(merged / "junit.xml"));
    EXPECT_TRUE(std::filesystem::exists(merged / "failures.txt"));
    EXPECT_TRUE(std::filesystem::exists(merged / "cases/stencil.limits.clear_readback/actual.png"));
}

TEST(Gate, MergingDifferentDriversNeedsAllowMixed) {
    const auto a = freshDir("mixed-a"), b = freshDir("mixed-b"), out = freshDir("mixed-out");
    ASSERT_EQ(runGlassay(limitsRun(a, {"--shard", "1/2"})).exitCode, 0);
    ASSERT_EQ(
        runGlassay(limitsRun(b, {"--shard", "2/2"}), {{"GALLIUM_DRIVER", "softpipe"}}).exitCode, 0);
    std::filesystem::remove_all(out);
    const Finished refused = runGlassay({"merge", a.string(), b.string(), "--out", out.string()});
    EXPECT_EQ(refused.exitCode, 2);
    EXPECT_NE(refused.err.find("--allow-mixed"), std::string::npos) << refused.err;
    EXPECT_FALSE(std::filesystem::exists(out / "results.json"));
    EXPECT_EQ(runGlassay({"merge", a.string(), b.string(), "--out", out.string(), "--allow-mixed"})
                  .exitCode,
              0);
}

TEST(Gate, MalformedListsStopTheRunBeforeAnythingIsWritten) {
    const auto dir = freshDir("gate-malformed");
    const auto badBaseline = writeFile(dir, "fails.txt", "# ok\na.b.c,Fail\ncubemap.x.y Fail\n");
    const auto badExpectation = writeFile(dir, "fails2.txt", "a.b.c,Broken\n");
    const auto badRegex = writeFile(dir, "skips.txt", "cubemap.(\n");
    const auto out = dir / "report";
    struct Bad {
        std::vector<std::string> args;
        std::string mentions;
    };
    const Bad bad[] = {
        {{"--baseline", badBaseline.string()}, "fails.txt:3"},
        {{"--baseline", badExpectation.string()}, "fails2.txt:1"},
        {{"--skips", badRegex.string()}, "skips.txt:1"},
        {{"--flakes", (dir / "missing.txt").string()}, "missing.txt"},
        {{"--shard", "3/2"}, "--shard"},
    };
    for (const Bad& b : bad) {
        std::vector<std::string> args = {"run", "--out", out.string()};
        args.insert(args.end(), b.args.begin(), b.args.end());
        const Finished f = runGlassay(args);
        EXPECT_EQ(f.exitCode, 2) << b.mentions;
        EXPECT_EQ(std::count(f.err.begin(), f.err.end(), '\n'), 1) << f.err;
        EXPECT_NE(f.err.find(b.mentions), std::string::npos) << f.err;
        EXPECT_FALSE(std::filesystem::exists(out)) << "nothing is written for " << b.mentions;
    }
}

TEST(Gate, StaleBaselineLinesAreReported) {
    const auto dir = freshDir("gate-stale");
    const auto baseline = writeFile(dir, "fails.txt", "cubemap.limits.no_such_case,Fail\n");
    const Finished f = runGlassay({"run", "--out", (dir / "report").string(), "--filter",
                                   "dot3.limits.*", "--baseline", baseline.string()});
    EXPECT_EQ(f.exitCode, 0);
    EXPECT_NE(f.out.find("stale baseline line"), std::string::npos) << f.out;
    const auto gate = readJson(dir / "report/results.json")["gate"];
    ASSERT_EQ(gate["stale"].size(), 1u);
    EXPECT_NE(std::string(gate["stale"][0]).find("no_such_case"), std::string::npos);
}

TEST(Compare, FindsTheRegressionsAFaultIntroduces) {
    const auto before = freshDir("cmp-before"), after = freshDir("cmp-after"),
               html = freshDir("cmp-html");
    ASSERT_EQ(
        runGlassay({"run", "--out", before.string(), "--filter", "cubemap.limits.*"}).exitCode, 0);
    ASSERT_EQ(runGlassay({"run", "--out", after.string(), "--filter", "cubemap.limits.*",
                          "--retries", "0"},
                         withFaults("crash-cube-face-upload"))
                  .exitCode,
              1);
    const Finished same = runGlassay({"compare", before.string(), before.string()});
    EXPECT_EQ(same.exitCode, 0) << same.out << same.err;
    const Finished f =
        runGlassay({"compare", before.string(), after.string(), "--out", html.string()});
    EXPECT_EQ(f.exitCode, 1) << f.out << f.err;
    EXPECT_NE(f.out.find(kCrashing), std::string::npos) << f.out;
    EXPECT_TRUE(std::filesystem::exists(html / "index.html"));
    EXPECT_EQ(runGlassay({"compare", before.string(), (html / "nothing").string()}).exitCode, 2);
}

}  // namespace
}  // namespace glassay::testing
