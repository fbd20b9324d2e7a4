#pragma once
// `glassay run` and `glassay info`: cases run in worker processes, so a crash or a hang inside
// the driver costs only the case that caused it.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/backend/backend.hpp"
#include "harness/gate/judge.hpp"
#include "harness/gate/shard.hpp"
#include "harness/registry.hpp"
#include "harness/runner/execute_case.hpp"
#include "harness/runner/run_stats.hpp"

namespace glassay::runner {

// Bad arguments or input: exit 2 with what() as the one line on stderr.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};
// No context could be created on the backend (the probe worker's answer says why): exit 3.
// A type of its own: a backend's ContextError reaches the CLI only through the probe's answer.
struct NoContextError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Told of each case as the run goes (gtest mode prints GoogleTest's lines from it). Called on
// the runner's thread; the run has one job when an observer may stop it.
struct RunObserver {
    virtual ~RunObserver() = default;
    virtual void started(const std::string& id) = 0;
    // The case's final result; true stops the run: no further case starts, the reports are
    // written with the cases finished so far and runSuite returns kExitStopped.
    virtual bool finished(const reports::CaseResult& r) = 0;
};

inline constexpr int kExitStopped = 4;

struct RunOptions {
    backend::Options backend;
    CaseSettings settings;
    std::vector<std::string> filters;
    // The APIs to run; empty: every API the backend can make a context of.
    std::vector<ClientApi> apis;
    int jobs = 1;
    double timeoutS = 60;
    gate::GateSetup gate;
    std::optional<gate::Shard> shard;
    // Unset: fork, unless GLASSAY_WORKER_SPAWN=exec asks for re-executed workers (for a tool
    // that must see every worker start from exec).
    std::optional<WorkerSpawn> spawn;
    RunStats* stats = nullptr;  // when given, filled with where the run's time went
    bool quiet = false;         // no progress lines and no summary line
    RunObserver* observer = nullptr;
    // When set, exactly these of the selected cases run, in this order (gtest mode: the cases
    // --gtest_filter names, suite by suite).
    std::optional<std::vector<std::string>> ids;
    // Keep the cases of the results.json already in the directory that this run does not run
    // (gtest mode: deqp-runner starts one process per group of cases, all into one directory).
    bool keepEarlierResults = false;
};

// The spawn mode to use: `asked`, else GLASSAY_WORKER_SPAWN ("exec" or "fork"), else fork.
WorkerSpawn chooseSpawn(std::optional<WorkerSpawn> asked);

// Runs the selected cases and writes DIR/results.json (while cases finish, at most once a
// second, and at the end), index.html, junit.xml, failures.txt, results.csv and failures.csv,
// holding DIR's lock (OutDirLock) throughout. Returns the exit code: 0 nothing failed, 1
// something failed, crashed or timed out, 130 interrupted, kExitStopped stopped by the
// observer. Throws UsageError (also when another run holds DIR), NoContextError.
int runSuite(const RunOptions& options, const Registry& registry);

// Describes a fresh context of each of `apis` (every API when empty), created in a worker process
// so that a driver that crashes while creating one is reported, not inherited: the first API's
// description, with "apis" listing each (ApiProbe::info). Throws NoContextError.
nlohmann::json probeContext(const backend::Options& backend, double timeoutS,
                            const std::vector<ClientApi>& apis = {},
                            std::optional<WorkerSpawn> spawn = std::nullopt);

// argv for `glassay worker ...` re-executing this binary.
std::vector<std::string> workerCommand(const backend::Options& backend, const CaseSettings& s);

}  // namespace glassay::runner
