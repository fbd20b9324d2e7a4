#pragma once
// GoogleTest's console lines for a glassay run, in the shapes deqp-runner parses. Internal to
// gtest mode.
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "harness/runner/runner.hpp"

namespace glassay::cli {

// "cubemap.explicit" of "cubemap.explicit.faces_16": GoogleTest's test suite.
std::string gtestSuiteOf(const std::string& id);

// A line of glassay's message made safe to print inside a test: one that deqp-runner would read
// as a status line (`[ WORD ] x` anywhere in it) has its brackets turned into parentheses.
std::string defusedMessageLine(const std::string& line);

class GtestPrinter : public runner::RunObserver {
  public:
    // `ids`: the cases of the run, for the per-suite counts.
    explicit GtestPrinter(std::vector<std::string> ids, std::FILE* out = stdout);

    void begin(const std::optional<std::string>& filter);
    void started(const std::string& id) override;
    // A crash or a timeout stops the run with the test still open: no status line follows.
    bool finished(const reports::CaseResult& r) override;
    // The closing lines; returns the exit code GoogleTest would (1 when a test failed).
    int end();

  private:
    void open(const std::string& id);
    void closeSuite();

    std::vector<std::string> ids_;
    std::FILE* out_;
    std::string openTest_, suite_;
    int suiteTests_ = 0;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), suiteStart_;
    std::vector<std::string> passed_, failed_, skipped_;
};

}  // namespace glassay::cli
