#pragma once
// Where a run's time goes outside the cases' own phases: worker start-up, the harness's work
// around each case body, and the runner's bookkeeping. `glassay bench` reads it; `glassay run`
// passes none and pays nothing for it.
#include <chrono>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/runner/execute_case.hpp"

namespace glassay::runner {

// How workers come to life. Fork: a copy of the runner, which has every library loaded and
// relocated already, calls the worker loop directly. Exec: the copy re-executes this binary
// (`glassay worker ...`), paying dynamic linking and static initialisation again.
enum class WorkerSpawn { Fork, Exec };

struct WorkerStartup {
    bool probe = false;        // the first worker, which describes the context before cases run
    double launch_s = 0;       // fork (and exec) as the runner sees it
    double to_main_s = 0;      // launch to the worker loop's first line: exec, dynamic linking,
                               // static initialisers, argument parsing
    double backend_s = 0;      // backend::open in the worker (OSMesa or the EGL display)
    double first_reply_s = 0;  // launch to its first answer, whatever it was
};

struct CaseCost {
    std::string id;
    int attempt = 1;
    double roundtrip_s = 0;    // the runner sent "run <id>" until it had parsed the result
    double to_worker_s = 0;    // of which: sent until the worker had read the command
    double to_runner_s = 0;    // the worker wrote its answer until the runner had parsed it
    HarnessTiming harness;     // the worker's split of the time around the case body
    double finished_at_s = 0;  // since the run started
};

struct RunStats {
    WorkerSpawn spawn = WorkerSpawn::Fork;
    double probe_s = 0;  // the first worker started, made a context and described it
    std::vector<WorkerStartup> workers;
    std::vector<CaseCost> cases;
    double results_json_s = 0;  // results.json, rewritten after every finished case
    int results_json_writes = 0;
    double final_reports_s = 0;   // failures.txt, index.html and junit.xml at the end
    double wall_s = 0;            // runSuite from start to return
    long worker_max_rss_kib = 0;  // the largest peak resident set of this run's workers
};

// Seconds on steady_clock, which is CLOCK_MONOTONIC: one clock for every process, so that a
// worker's *_ns readings and the runner's own can be subtracted.
double monotonicSeconds(std::chrono::steady_clock::time_point t);

// Notes a worker's first answer, whatever it was, `launched` at that time. A worker's first
// answer carries (under "worker") the monotonic times at which its loop started and its backend
// was open; `readyAt` receives the latter in seconds, and stays as it is when the answer has none.
void noteFirstReply(WorkerStartup& st, std::chrono::steady_clock::time_point launched,
                    const nlohmann::json& reply, double& readyAt);

// The cost of one attempt that was asked for at monotonic second `sent` and answered at `now`;
// `harness` is the worker's split of its time (the "harness" of its answer; null when none).
// finished_at_s is left for the caller.
CaseCost caseCost(std::string id, int attempt, double sent, double now,
                  const nlohmann::json& harness);

}  // namespace glassay::runner
