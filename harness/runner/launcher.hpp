#pragma once
// Starting workers, forked or re-executed, and the first one, which describes the context before
// any case runs. Internal to the runner.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/backend/backend.hpp"
#include "harness/registry.hpp"
#include "harness/runner/execute_case.hpp"
#include "harness/runner/run_stats.hpp"
#include "harness/runner/worker_main.hpp"
#include "harness/runner/worker_process.hpp"

namespace glassay::runner {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t);

// Starts workers the way the run asked for, and notes how long each took to come up.
class Launcher {
  public:
    Launcher(const backend::Options& b, const CaseSettings& s, const Registry& registry,
             WorkerSpawn spawn, RunStats* stats);

    struct Started {
        std::unique_ptr<WorkerProcess> proc;
        Clock::time_point at;
        int statsIndex = -1;  // into stats->workers; -1 once its start-up is noted
        double readyAt = 0;   // monotonic seconds at which its backend was open
    };

    Started start(bool probe);

    // A worker's first answer carries the monotonic times at which its loop started and its
    // backend was open.
    void noteReply(Started& w, const nlohmann::json& reply);

  private:
    WorkerSpawn spawn_;
    RunStats* stats_;
    const Registry& registry_;
    WorkerArgs workerArgs_;
    std::vector<std::string> command_;
};

// A worker's last output, for the message that says why it gave no result.
std::string tailForMessage(const std::string& tail);

// Starts the first worker and asks it to describe its context into `info`; that worker then runs
// cases too. Throws NoContextError, or UsageError for a bad --backend or --device.
Launcher::Started startProbe(Launcher& launcher, const backend::Options& b, double timeoutS,
                             nlohmann::json& info);

// Loads the PNG module in the runner, before any worker starts. Throws UsageError.
void loadPngCodecForWorkers();

}  // namespace glassay::runner
