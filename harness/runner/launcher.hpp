#pragma once
// Starting workers, forked or re-executed, and the first one, which describes the context before
// any case runs. Internal to the runner.
#include <chrono>
#include <map>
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

// What the first worker said about the contexts of each API the run asked for.
struct ApiProbe {
    // The description of the first API that has a context ("api", "backend", "gl_version", ...
    // as describeContext gives them), and "apis": every asked API's, or {"api", "available":
    // false, "reason"} for one that has none.
    nlohmann::json info;
    std::vector<ClientApi> available;
    // The APIs without a context and why; `byDesign` those the backend cannot make at all
    // (backend::ApiUnavailable: OSMesa and OpenGL ES), which an unasked-for default run drops.
    std::map<ClientApi, std::string> unavailable;
    std::vector<ClientApi> byDesign;
};

// Starts the first worker and asks it to describe a context of each of `apis`; that worker then
// runs cases too. Throws NoContextError when desktop GL is among them and has no context, or
// UsageError for a bad --backend or --device.
Launcher::Started startProbe(Launcher& launcher, const backend::Options& b, double timeoutS,
                             const std::vector<ClientApi>& apis, ApiProbe& probe);

// Loads the PNG module in the runner, before any worker starts. Throws UsageError.
void loadPngCodecForWorkers();

}  // namespace glassay::runner
