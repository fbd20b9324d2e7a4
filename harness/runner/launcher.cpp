#include "harness/runner/launcher.hpp"

#include <poll.h>

#include <cstdlib>
#include <functional>
#include <string_view>

#include <fmt/format.h>

#include "harness/runner/host.hpp"
#include "harness/runner/runner.hpp"
#include "reports/writers.hpp"

namespace glassay::runner {

namespace {

// Waits for one JSON line from a worker; nullopt with `why` set when it died or timed out.
std::optional<nlohmann::json> awaitReply(WorkerProcess& w, double timeoutS, std::string& why) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeoutS);
    for (;;) {
        w.readOutput();
        for (const std::string& line : w.readResults()) {
            auto j = nlohmann::json::parse(line, nullptr, false);
            if (!j.is_discarded()) return j;
        }
        if (w.resultEof()) {
            why = w.kill();
            return std::nullopt;
        }
        const auto left =
            std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
        if (left.count() <= 0) {
            w.kill();
            why = fmt::format("no answer within {} s", timeoutS);
            return std::nullopt;
        }
        pollfd fds[2] = {{w.resultFd(), POLLIN, 0}, {w.outputFd(), POLLIN, 0}};
        poll(fds, w.outputEof() ? 1 : 2, static_cast<int>(left.count()));
    }
}

}  // namespace

double secondsSince(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

Launcher::Launcher(const backend::Options& b, const CaseSettings& s, const Registry& registry,
                   WorkerSpawn spawn, RunStats* stats)
    : spawn_(spawn), stats_(stats), registry_(registry) {
    workerArgs_.backend = b;
    workerArgs_.settings = s;
    if (spawn == WorkerSpawn::Exec) command_ = workerCommand(b, s);
    if (stats_) stats_->spawn = spawn;
}

Launcher::Started Launcher::start(bool probe) {
    Started w;
    w.at = Clock::now();
    if (spawn_ == WorkerSpawn::Exec)
        w.proc = std::make_unique<WorkerProcess>(command_);
    else
        w.proc = std::make_unique<WorkerProcess>(
            std::function<int()>([this] { return workerMain(workerArgs_, registry_); }));
    if (stats_) {
        WorkerStartup st;
        st.probe = probe;
        st.launch_s = secondsSince(w.at);
        stats_->workers.push_back(st);
        w.statsIndex = static_cast<int>(stats_->workers.size()) - 1;
    }
    return w;
}

void Launcher::noteReply(Started& w, const nlohmann::json& reply) {
    if (!stats_ || w.statsIndex < 0) return;
    WorkerStartup& st = stats_->workers[static_cast<std::size_t>(w.statsIndex)];
    w.statsIndex = -1;
    noteFirstReply(st, w.at, reply, w.readyAt);
}

std::string tailForMessage(const std::string& tail) {
    constexpr std::size_t kShown = 1500;
    if (tail.empty()) return "it printed nothing";
    const std::string shown =
        tail.size() > kShown ? "..." + tail.substr(tail.size() - kShown) : tail;
    return "its output ended with:\n" + shown;
}

Launcher::Started startProbe(Launcher& launcher, const backend::Options& b, double timeoutS,
                             const std::vector<ClientApi>& apis, ApiProbe& probe) {
    Launcher::Started started = launcher.start(true);
    WorkerProcess* w = started.proc.get();
    probe.info = {{"backend", b.name}, {"api", toString(apis.front())}};
    nlohmann::json described = nlohmann::json::array();
    for (ClientApi api : apis) {
        std::string why;
        w->send("info " + std::string(toString(api)));
        auto reply = awaitReply(*w, timeoutS, why);
        if (reply) launcher.noteReply(started, *reply);
        if (!reply) {
            const std::string what =
                api == ClientApi::Gl ? "no context" : fmt::format("no {} context", toString(api));
            throw NoContextError(
                fmt::format("{} could be created on backend {}: the process creating it {}; {}",
                            what, b.name, why, tailForMessage(w->outputTail())));
        }
        if (reply->contains("error")) {
            const std::string err = (*reply)["error"].get<std::string>();
            if (err.rfind("usage: ", 0) == 0) throw UsageError(err.substr(7));
            if (api == ClientApi::Gl)
                throw NoContextError("no context could be created on backend " + b.name + ": " +
                                     err);
            probe.unavailable[api] = err;
            if (reply->value("by_design", false)) probe.byDesign.push_back(api);
            described.push_back({{"api", toString(api)}, {"available", false}, {"reason", err}});
            continue;
        }
        nlohmann::json info = (*reply)["info"];
        if (probe.available.empty()) probe.info = info;
        probe.available.push_back(api);
        info["available"] = true;
        described.push_back(std::move(info));
    }
    probe.info["apis"] = std::move(described);
    return started;
}

// Forked workers inherit what the runner has loaded: the PNG module is loaded once, here, rather
// than by every worker (and every retry's fresh one) at its first image. Exec'd workers load it
// again, but a missing module is one line and exit 2 before any case, not a crash in each.
void loadPngCodecForWorkers() {
    try {
        reports::loadPngCodec();
    } catch (const std::runtime_error& e) {
        throw UsageError(std::string(e.what()) + "; --images none runs without it");
    }
}

std::vector<std::string> workerCommand(const backend::Options& b, const CaseSettings& s) {
    std::vector<std::string> argv = {selfExe(),   "worker",
                                     "--backend", b.name,
                                     "--out",     s.outDir.string(),
                                     "--size",    fmt::format("{}x{}", s.width, s.height),
                                     "--images",  std::string(toString(s.images))};
    if (b.device) {
        argv.push_back("--device");
        argv.push_back(std::to_string(*b.device));
    }
    return argv;
}

WorkerSpawn chooseSpawn(std::optional<WorkerSpawn> asked) {
    if (asked) return *asked;
    const char* env = std::getenv("GLASSAY_WORKER_SPAWN");
    return env && std::string_view(env) == "exec" ? WorkerSpawn::Exec : WorkerSpawn::Fork;
}

}  // namespace glassay::runner
