#include "harness/runner/worker_main.hpp"

#include <unistd.h>

#include <iostream>
#include <sstream>
#include <string>

namespace glassay::runner {

namespace {

void reply(int fd, const nlohmann::json& j) {
    std::string line = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
    for (std::size_t off = 0; off < line.size();) {
        const ssize_t n = write(fd, line.data() + off, line.size() - off);
        if (n <= 0) _exit(70);  // the runner is gone; nothing left to report to
        off += static_cast<std::size_t>(n);
    }
}

}  // namespace

int workerMain(const WorkerArgs& args, const Registry& registry) {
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

    for (std::string line; std::getline(std::cin, line);) {
        if (line == "info") {
            if (!backend) {
                reply(args.resultFd, {{"error", openError}});
                continue;
            }
            try {
                reply(args.resultFd, {{"info", describeContext(*backend)}});
            } catch (const std::exception& e) {
                reply(args.resultFd, {{"error", e.what()}});
            }
        } else if (line.rfind("run ", 0) == 0) {
            std::istringstream words(line.substr(4));
            std::string id;
            int attempt = 1;
            words >> id >> attempt;
            const Case* c = registry.find(id);
            if (!c) {
                reply(args.resultFd, {{"error", "unknown case " + id}});
                continue;
            }
            reports::CaseResult r;
            if (backend) {
                r = executeCase(*c, *backend, args.settings, attempt);
            } else {
                r.id = c->info.id;
                r.feature = c->feature();
                r.description = c->info.description;
                r.status = Status::Crash;
                r.message = "no GL context for this case: " + openError;
            }
            reply(args.resultFd, {{"result", reports::toJson(r)}});
        } else {
            reply(args.resultFd, {{"error", "unknown command: " + line}});
        }
    }
    return 0;
}

}  // namespace glassay::runner
