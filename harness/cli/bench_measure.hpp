#pragma once
// One measured run of the suite for `glassay bench`: the runner's results and its RunStats, with
// the memory and load around it.
#include <optional>
#include <string>
#include <vector>

#include "harness/backend/backend.hpp"
#include "harness/gate/shard.hpp"
#include "harness/registry.hpp"
#include "harness/runner/run_stats.hpp"
#include "reports/results.hpp"

namespace glassay::cli {

struct RunSpec {
    std::string label;  // also the report directory's name under --out
    backend::Options backend;
    std::vector<std::string> filters;
    std::vector<ClientApi> apis;  // empty: every API the backend can create
    int width = 256, height = 256;
    int jobs = 2;
    double timeoutS = 60;
    runner::WorkerSpawn spawn = runner::WorkerSpawn::Fork;
    ImagePolicy images = ImagePolicy::All;
    std::optional<gate::Shard> shard;  // a subset with the same mix of families
    std::string outDir;
};

struct Measured {
    RunSpec spec;
    int exitCode = 0;  // the runner's: 1 only says that some case failed
    reports::RunResults results;
    runner::RunStats stats;
    double load_before = 0, load_after = 0;  // one-minute load average
    double self_max_rss_mib = 0;             // getrusage(RUSAGE_SELF): this process, the runner
    double children_max_rss_mib = 0;  // getrusage(RUSAGE_CHILDREN): every worker reaped so far
};

// Runs the suite once: every case once (no retries, so a failing case costs what a passing one
// does), no progress output. Throws what runner::runSuite throws.
Measured measure(const RunSpec& spec, const Registry& registry);

}  // namespace glassay::cli
