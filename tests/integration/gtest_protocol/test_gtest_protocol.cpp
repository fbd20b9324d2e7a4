// glassay under deqp-runner's gtest-runner rules (an independent model of them, mini_deqp_runner),
// with a crash and a hang in the driver: the statuses deqp-runner would derive are glassay's own.
// And the shapes of glassay's GoogleTest lines are those of a real GoogleTest binary.
#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "glassay_process.hpp"
#include "mini_deqp_runner.hpp"
#include "reports/writers.hpp"

namespace glassay::testing {
namespace {

// Thirteen cases: pass, warn (max_size_face_definable on Mesa), fail (seamless_toggle under
// cube-seamless-ignored), skip (gles1 on OSMesa), crash (faces_must_be_square) and two hangs.
const std::vector<std::string> kSelection = {"--api",    "gl,gles1",
                                             "--filter", "cubemap.limits.*",
                                             "--filter", "gles1.cubemap.limits.*",
                                             "--filter", "aniso.limits.*",
                                             "--images", "none"};
const char* kFaults = "crash-cube-face-upload,hang-aniso-parameter,cube-seamless-ignored";

DeqpStatus asDeqpRunnerSees(reports::Status s) {
    using reports::Status;
    switch (s) {
        case Status::Pass:
        case Status::Warn:
            return DeqpStatus::Pass;  // a warn is OK, its warning in the log
        case Status::Fail:
            return DeqpStatus::Fail;
        case Status::Skip:
            return DeqpStatus::Skip;
        case Status::Crash:
            return DeqpStatus::Crash;
        case Status::Timeout:
            return DeqpStatus::Timeout;
        default:
            return DeqpStatus::Missing;  // the gate's statuses: not with --retries 0
    }
}

TEST(GtestProtocol, DeqpRunnersStatusesAreGlassaysOwn) {
    // glassay's own run of the same cases, timed by itself.
    std::vector<std::string> args = {"--timeout", "5", "--retries", "0", "--jobs", "2"};
    args.insert(args.end(), kSelection.begin(), kSelection.end());
    const nlohmann::json own = runForResults("gtest-own", args, withFaults(kFaults));
    const auto ownDir = std::filesystem::temp_directory_path() /
                        ("glassay-it-" + std::to_string(getpid()) + "-gtest-own");

    const auto cwd = freshDir("gtest-deqp");
    MiniDeqpRunner runner;
    runner.command = {GLASSAY_BINARY};
    runner.command.insert(runner.command.end(), kSelection.begin(), kSelection.end());
    runner.env = withFaults(kFaults);
    runner.env.push_back({"DEQP_RUNNER_THREAD", "1"});
    runner.cwd = cwd.string();
    runner.testTimeoutS = 5;
    const std::vector<std::string> listed = runner.list();
    ASSERT_EQ(listed.size(), own["cases"].size());
    const std::map<std::string, DeqpStatus> seen = runner.run(listed);
    // The crash and each hang ended an invocation; the rest ran in fresh ones.
    EXPECT_GE(runner.invocations, 4);

    std::set<std::string> statusesSeen;
    for (const auto& c : own["cases"]) {
        const std::string id = c["id"];
        const auto status = *reports::statusFromString(c["status"].get<std::string>());
        ASSERT_TRUE(seen.count(id)) << id;
        EXPECT_STREQ(toString(seen.at(id)), toString(asDeqpRunnerSees(status))) << id;
        statusesSeen.insert(c["status"].get<std::string>());
    }
    EXPECT_EQ(statusesSeen,
              (std::set<std::string>{"pass", "warn", "fail", "skip", "crash", "timeout"}));

    // gtest mode's own report, in the thread's default directory, over every invocation: each
    // case that ended there with glassay's status; a hang is killed by the runner, unrecorded.
    const auto mine = reports::readResultsJson(cwd / "glassay-gtest/thread-1/results.json");
    std::map<std::string, reports::Status> recorded;
    for (const auto& c : mine.cases) recorded[c.id] = c.status;
    for (const auto& c : own["cases"]) {
        const std::string id = c["id"];
        if (c["status"] == "timeout")
            EXPECT_FALSE(recorded.count(id)) << id;
        else
            EXPECT_EQ(reports::toString(recorded.at(id)), c["status"].get<std::string>()) << id;
    }

    // glassay run's deqp-runner files: every case, and the three that fail.
    const std::string resultsCsv = readText(ownDir / "results.csv");
    EXPECT_EQ(std::count(resultsCsv.begin(), resultsCsv.end(), '\n'), 13);
    EXPECT_EQ(readText(ownDir / "failures.csv"),
              "aniso.limits.below_one_is_invalid,Timeout\n"
              "aniso.limits.parameter_round_trip,Timeout\n"
              "cubemap.limits.faces_must_be_square,Crash\n"
              "cubemap.limits.seamless_toggle,Fail\n");
}

TEST(GtestProtocol, AnUnknownGtestFlagIsOneLineAndExitTwo) {
    const Finished f = runGlassay({"--gtest_repeat=3", "--gtest_list_tests"});
    EXPECT_EQ(f.exitCode, 2);
    EXPECT_EQ(f.out, "");
    EXPECT_TRUE(std::regex_match(f.err, std::regex("glassay: --gtest_repeat=3: [^\n]*\n")))
        << f.err;
}

}  // namespace
}  // namespace glassay::testing
