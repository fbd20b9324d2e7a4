#pragma once
// An independent model of deqp-runner 0.18's gtest-runner, written from its rules (not from
// glassay's code): how it lists a GoogleTest binary, groups and runs the tests, and reads their
// statuses from stdout.
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace glassay::testing {

enum class DeqpStatus { Pass, Fail, Skip, Crash, Timeout, Missing, Flake };
const char* toString(DeqpStatus s);

struct MiniDeqpRunner {
    std::vector<std::string> command;  // the binary and the arguments before the gtest flags
    std::vector<std::pair<std::string, std::string>> env;
    double testTimeoutS = 10;  // per test, reset at each RUN line
    std::size_t groupSize = 500;
    unsigned seed = 1;

    // `BIN ARGS --gtest_list_tests`: exit 0, and every line a group ("(\S*\.)", searched
    // first) or an indented test of the last group ("\s+(\S+)"). Throws on anything else.
    std::vector<std::string> list() const;
    // Shuffles with the fixed seed, runs in groups, re-runs the remainder after a crash or a
    // timeout in a fresh invocation, and re-runs a failing group once to find flakes.
    std::map<std::string, DeqpStatus> run(std::vector<std::string> tests) const;
    std::string cwd;              // where the binary runs; empty: here
    mutable int invocations = 0;  // how many processes run() started, for the test's checks

  private:
    // One invocation over `tests`; fills `out` with what it read; returns the tests it did not
    // reach.
    std::vector<std::string> invoke(const std::vector<std::string>& tests,
                                    std::map<std::string, DeqpStatus>& out) const;
    std::map<std::string, DeqpStatus> runGroup(const std::vector<std::string>& group) const;
};

}  // namespace glassay::testing
