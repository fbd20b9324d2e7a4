#pragma once
// glassay as a GoogleTest binary, for deqp-runner's `gtest-runner run --gtest glassay -- ARGS`:
// --gtest_list_tests lists the cases as GoogleTest does, --gtest_filter=PATTERNS runs them and
// prints only GoogleTest's lines. A case id is its gtest name unchanged: the group is the id up
// to its last dot, the test the rest.
#include <optional>
#include <string>
#include <vector>

#include "harness/registry.hpp"
#include "harness/runner/runner.hpp"

namespace glassay::cli {

struct GtestRequest {
    bool listTests = false;
    std::optional<std::string> filter;
};

// Takes the --gtest_* flags out of `args` (args[0] is the program); nullopt when there are none.
// Throws runner::UsageError for a --gtest_ flag glassay does not know.
std::optional<GtestRequest> takeGtestFlags(std::vector<std::string>& args);

// Which run flags the command line gave: gtest mode has its own defaults for the others.
struct GivenRunFlags {
    bool out = false, timeout = false, retries = false;
};

// Lists or runs. `o` is what the run flags asked for. Returns the exit code (0, or 1 when a case
// failed); a case that crashes (or exceeds a --timeout given) ends this process by SIGABRT right
// after its RUN line, as a GoogleTest binary would. Throws what runSuite throws.
int gtestCommand(const GtestRequest& request, runner::RunOptions o, const Registry& registry,
                 const GivenRunFlags& given);

}  // namespace glassay::cli
