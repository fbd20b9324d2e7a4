// One run per report directory, and a wedged driver that does not triple the run's time.
#include <signal.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "glassay_process.hpp"

namespace glassay::testing {
namespace {

TEST(RunLock, ASecondRunOnTheSameDirectoryExitsTwoAndAStaleLockIsTakenOver) {
    const auto dir = freshDir("lock");
    // The first run holds the directory: its one case hangs for up to 60 s.
    GlassayProcess first(
        {"run", "--out", dir.string(), "--filter", "aniso.limits.parameter_round_trip", "--timeout",
         "60", "--images", "none"},
        withFaults("hang-aniso-parameter"));
    const auto lockFile = dir / ".glassay.lock";
    for (int i = 0; i < 200 && (!std::filesystem::exists(lockFile) ||
                                std::filesystem::file_size(lockFile) == 0);
         ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));

    const Finished second = runGlassay({"run", "--out", dir.string(), "--filter",
                                        "cubemap.limits.max_texture_size", "--images", "none"});
    EXPECT_EQ(second.exitCode, 2);
    EXPECT_NE(second.err.find("another glassay run is writing this report directory (process " +
                              std::to_string(first.pid()) + ", started "),
              std::string::npos)
        << second.err;
    EXPECT_EQ(std::count(second.err.begin(), second.err.end(), '\n'), 1) << second.err;

    // Killed, the first run cannot release its lock: the next run takes it over and says so.
    kill(first.pid(), SIGKILL);
    first.wait();
    const Finished third = runGlassay({"run", "--out", dir.string(), "--filter",
                                       "cubemap.limits.max_texture_size", "--images", "none"});
    EXPECT_EQ(third.exitCode, 0) << third.err;
    EXPECT_NE(third.err.find("took over the lock of a run that is gone (process " +
                             std::to_string(first.pid())),
              std::string::npos)
        << third.err;
    EXPECT_EQ(readJson(dir / "results.json")["cases"].size(), 1u);
}

TEST(TimeoutRetries, AWedgedDriverStopsRetryingTimeouts) {
    const auto dir = freshDir("wedged");
    // Six cases that hang, one job, two retries: the first two are retried once (not twice),
    // after the third in a row none is.
    const auto start = std::chrono::steady_clock::now();
    const Finished f =
        runGlassay({"run", "--out", dir.string(), "--filter", "aniso.limits.p*", "--filter",
                    "aniso.limits.below*", "--filter", "aniso.state.*_round_trip", "--filter",
                    "aniso.state.*_below_one", "--timeout", "2", "--jobs", "1", "--retries", "2",
                    "--images", "none"},
                   withFaults("hang-aniso-parameter"));
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(f.exitCode, 1) << f.err;
    const auto j = readJson(dir / "results.json");
    ASSERT_EQ(j["cases"].size(), 6u);
    std::vector<std::size_t> attempts;
    for (const auto& c : j["cases"]) {
        EXPECT_EQ(c["status"], "timeout") << c["id"];
        attempts.push_back(c["attempts"].size());
    }
    std::sort(attempts.begin(), attempts.end());
    EXPECT_EQ(attempts, (std::vector<std::size_t>{1, 1, 1, 1, 2, 2}));
    EXPECT_NE(f.out.find("3 cases in a row timed out"), std::string::npos) << f.out;
    EXPECT_TRUE(j["gate"].contains("timeout_retries_stopped_at"));
    // Eight timeouts of 2 s; before, eighteen.
    EXPECT_LT(took, 30);
}

}  // namespace
}  // namespace glassay::testing
