#pragma once
// `glassay bench`: runs the suite and prints where the time goes (phases summed and per family,
// fixed cost per case, GL share, peak memory, the slowest cases); --scaling adds how time grows
// with pixels, jobs and the number of cases. Writes OUT/bench.json.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "harness/registry.hpp"

namespace glassay::cli {

struct BenchOptions {
    std::string backend = "osmesa";
    int device = -1;
    std::vector<std::string> filters;
    std::vector<std::string> apis;  // --api names; empty: every API the backend can create
    int jobs = 2;
    std::string size = "256x256";
    std::string out = "glassay-bench";
    double timeoutS = 60;
    bool scaling = false;
    std::string spawn;  // "fork" or "exec"; empty: as `glassay run` would
    std::string images = "all";
};

// Adds the subcommand and its options to `app`.
CLI::App* addBenchCommand(CLI::App& app, BenchOptions& options);

// Returns 0 when every run finished (whatever the cases' verdicts), 130 when interrupted.
// Throws runner::UsageError (exit 2) and runner::NoContextError (exit 3).
int benchCommand(const BenchOptions& options, const Registry& registry);

}  // namespace glassay::cli
