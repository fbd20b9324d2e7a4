#pragma once
// The worker side of the runner. A worker reads commands on stdin, one per line:
//   info        -> {"info": {...describeContext...}} or {"error": "..."}
//   run <id> [attempt] -> {"result": {...case result...}}
// and answers each with one JSON line on its result descriptor. Its stdout and stderr belong to
// the driver (the runner keeps their tail for crash reports). It exits at end of input.
#include "harness/backend/backend.hpp"
#include "harness/registry.hpp"
#include "harness/runner/execute_case.hpp"

namespace glassay::runner {

struct WorkerArgs {
    backend::Options backend;
    CaseSettings settings;
    int resultFd = 3;
};

int workerMain(const WorkerArgs& args, const Registry& registry);

}  // namespace glassay::runner
