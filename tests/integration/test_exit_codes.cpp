// Exit codes and the one line on stderr for bad input; an interrupted run keeps what finished.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <thread>

#include "glassay_process.hpp"
#include "reports/writers.hpp"

namespace glassay::testing {
namespace {

void expectUsageError(const std::vector<std::string>& args, const std::string& mentions) {
    const Finished f = runGlassay(args);
    EXPECT_EQ(f.exitCode, 2) << f.err;
    EXPECT_EQ(std::count(f.err.begin(), f.err.end(), '\n'), 1) << f.err;
    EXPECT_NE(f.err.find(mentions), std::string::npos) << f.err;
}

TEST(ExitCodes, BadArgumentsGiveOneLineAndExit2) {
    expectUsageError({"run", "--backend", "vulkan"}, "--backend");
    expectUsageError({"run", "--jobs", "0"}, "--jobs");
    expectUsageError({"run", "--timeout", "-1"}, "--timeout");
    expectUsageError({"run", "--size", "12x"}, "--size");
    expectUsageError({"run", "--filter", "no.such.case*"}, "no.such.case*");
    expectUsageError({"run", "--bogus"}, "--bogus");
    expectUsageError({"frobnicate"}, "frobnicate");
    expectUsageError({"run", "--backend", "egl", "--device", "99"}, "--device 99");
    expectUsageError({"report", "/nonexistent/glassay"}, "results.json");
}

TEST(ExitCodes, AMalformedResultsFileIsRejectedAndLeftAsItWas) {
    const auto dir = freshDir("bad-results");
    const std::string broken = "{\"schema\": \"glassay.results.v1\", \"cases\": [";
    reports::writeFileAtomically(dir / "results.json", broken);
    const Finished f = runGlassay({"report", dir.string()});
    EXPECT_EQ(f.exitCode, 2);
    EXPECT_EQ(std::count(f.err.begin(), f.err.end(), '\n'), 1) << f.err;
    EXPECT_EQ(readText(dir / "results.json"), broken);
    EXPECT_FALSE(std::filesystem::exists(dir / "index.html"));
}

TEST(ExitCodes, NoContextExits3) {
    // Mesa's OSMesa cannot create a context for a Gallium driver that does not exist (it
    // crashes doing so on Debian 12's Mesa 22.3, as it does for zink here): contained all the same.
    const auto dir = freshDir("no-context");
    const Finished f = runGlassay({"run", "--out", dir.string()}, {{"GALLIUM_DRIVER", "bogus"}});
    EXPECT_EQ(f.exitCode, 3) << f.out << f.err;
    EXPECT_NE(f.err.find("no context could be created on backend osmesa"), std::string::npos)
        << f.err;
    EXPECT_EQ(runGlassay({"info"}, {{"GALLIUM_DRIVER", "bogus"}}).exitCode, 3);
}

TEST(ExitCodes, AnInterruptedRunLeavesValidResultsHoldingWhatFinished) {
    const auto dir = freshDir("interrupt");
    GlassayProcess p({"run", "--out", dir.string(), "--filter", "aniso.limits.*", "--jobs", "1"},
                     withFaults("hang-aniso-parameter"));
    // With one worker the third case finishes before the fourth hangs.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    std::size_t finished = 0;
    while (finished < 3 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        try {
            finished = reports::readResultsJson(dir / "results.json").cases.size();
        } catch (const reports::ResultsError&) {
            // not written yet
        }
    }
    ASSERT_EQ(finished, 3u);
    kill(p.pid(), SIGINT);
    const Finished f = p.wait();
    EXPECT_EQ(f.exitCode, 130) << f.out << f.err;
    const auto results = reports::readResultsJson(dir / "results.json");
    EXPECT_EQ(results.cases.size(), 3u);
    EXPECT_TRUE(std::filesystem::exists(dir / "index.html"));
    EXPECT_NE(f.out.find("interrupted"), std::string::npos) << f.out;
}

}  // namespace
}  // namespace glassay::testing
