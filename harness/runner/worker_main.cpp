#include "harness/runner/worker_main.hpp"

#include <malloc.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>

namespace glassay::runner {

namespace {

void writeLine(int fd, const nlohmann::json& j) {
    std::string line = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
    for (std::size_t off = 0; off < line.size();) {
        const ssize_t n = write(fd, line.data() + off, line.size() - off);
        if (n <= 0) _exit(70);  // the runner is gone; nothing left to report to
        off += static_cast<std::size_t>(n);
    }
}

std::int64_t monotonicNs() {
    // steady_clock is CLOCK_MONOTONIC, one clock for every process: the runner subtracts it from
    // its own readings to see how long start-up took.
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

nlohmann::json toJson(const HarnessTiming& t) {
    return {{"clean_s", t.clean_s},        {"context_s", t.context_s},   {"fbo_s", t.fbo_s},
            {"body_s", t.body_s},          {"teardown_s", t.teardown_s}, {"memo_hits", t.memo_hits},
            {"memo_misses", t.memo_misses}};
}

// A worker allocates and frees the same image-sized buffers case after case. glibc's defaults
// hand buffers above 128 KiB back to the kernel (mmap, heap trimming), and every case then pays
// page faults to map them again (docs/benchmark.md has the counts). Keeping them in the heap
// costs no more memory than the largest case already needs.
void keepFreedMemoryForTheNextCase() {
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

}  // namespace

int workerMain(const WorkerArgs& args, const Registry& registry) {
    const std::int64_t enteredNs = monotonicNs();
    keepFreedMemoryForTheNextCase();
    // The backend (EGL display, OSMesa library state) lives as long as the worker; contexts are
    // made fresh for each case so that no GL state leaks from one case into the next.
    std::unique_ptr<backend::Backend> backend;
    std::string openError;
    try {
        backend = backend::open(args.backend);
    } catch (const backend::BackendOptionError& e) {
        openError = std::string("usage: ") + e.what();  // the runner turns this into exit 2
    } catch (const std::exception& e) {
        openError = e.what();
    }
    // Start-up times ride along with the first answer, whatever it is.
    nlohmann::json startup = {{"entered_ns", enteredNs}, {"ready_ns", monotonicNs()}};
    auto reply = [&](nlohmann::json j) {
        if (!startup.is_null()) j["worker"] = std::exchange(startup, nullptr);
        writeLine(args.resultFd, j);
    };

    ReferenceMemo memo(referenceMemoEnabledByEnvironment());
    for (std::string line; std::getline(std::cin, line);) {
        if (line == "info" || line.rfind("info ", 0) == 0) {
            // "info" describes desktop GL; "info gles1" an OpenGL ES 1.1 context.
            const auto api =
                line == "info" ? std::optional(ClientApi::Gl) : clientApiFromString(line.substr(5));
            if (!backend || !api) {
                reply({{"error", backend ? "unknown API in: " + line : openError}});
                continue;
            }
            try {
                reply({{"info", describeContext(*backend, *api)}});
            } catch (const backend::ApiUnavailable& e) {
                reply({{"error", e.what()}, {"by_design", true}});
            } catch (const std::exception& e) {
                reply({{"error", e.what()}});
            }
        } else if (line.rfind("run ", 0) == 0) {
            const std::int64_t receivedNs = monotonicNs();
            std::istringstream words(line.substr(4));
            std::string id;
            int attempt = 1;
            words >> id >> attempt;
            const Case* c = registry.find(id);
            if (!c) {
                reply({{"error", "unknown case " + id}});
                continue;
            }
            reports::CaseResult r;
            HarnessTiming harness;
            if (backend) {
                r = executeCase(*c, *backend, args.settings, attempt, &harness, &memo);
            } else {
                r.id = c->info.id;
                r.api = std::string(toString(c->info.api));
                r.feature = c->feature();
                r.description = c->info.description;
                r.status = Status::Crash;
                r.message = "no GL context for this case: " + openError;
            }
            nlohmann::json j = {{"result", reports::toJson(r)}, {"harness", toJson(harness)}};
            // When the command arrived and the answer left: the runner's view of the round
            // trip, less these, is the pipes' and its own latency.
            j["harness"]["received_ns"] = receivedNs;
            j["harness"]["replied_ns"] = monotonicNs();
            reply(std::move(j));
        } else {
            reply({{"error", "unknown command: " + line}});
        }
    }
    return 0;
}

}  // namespace glassay::runner
