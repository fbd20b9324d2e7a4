#include "harness/runner/runner.hpp"

#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <ctime>
#include <fstream>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "harness/runner/progress.hpp"
#include "harness/runner/worker_process.hpp"
#include "harness/version.hpp"
#include "reports/writers.hpp"

namespace glassay::runner {

namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t gInterrupted = 0;  // set by SIGINT/SIGTERM; the loop checks it
extern "C" void onInterrupt(int) {
    gInterrupted = 1;
}

// Installed for the run only, without SA_RESTART, so that poll() returns at once.
class InterruptGuard {
  public:
    InterruptGuard() {
        gInterrupted = 0;
        struct sigaction sa = {};
        sa.sa_handler = onInterrupt;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, &oldInt_);
        sigaction(SIGTERM, &sa, &oldTerm_);
        struct sigaction ign = {};
        ign.sa_handler = SIG_IGN;
        sigaction(SIGPIPE, &ign, &oldPipe_);
    }
    ~InterruptGuard() {
        sigaction(SIGINT, &oldInt_, nullptr);
        sigaction(SIGTERM, &oldTerm_, nullptr);
        sigaction(SIGPIPE, &oldPipe_, nullptr);
    }

  private:
    struct sigaction oldInt_ = {}, oldTerm_ = {}, oldPipe_ = {};
};

std::string selfExe() {
    std::error_code ec;
    auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) throw std::runtime_error("cannot find the glassay executable: " + ec.message());
    return p.string();
}

std::string isoNowUtc() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

std::string hostName() {
    char buf[256] = {};
    if (gethostname(buf, sizeof buf - 1) != 0) return "";
    return buf;
}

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

std::string tailForMessage(const std::string& tail) {
    constexpr std::size_t kShown = 1500;
    if (tail.empty()) return "it printed nothing";
    const std::string shown =
        tail.size() > kShown ? "..." + tail.substr(tail.size() - kShown) : tail;
    return "its output ended with:\n" + shown;
}

reports::Environment environmentFrom(const nlohmann::json& info) {
    reports::Environment e;
    e.backend = info.value("backend", "");
    e.gl_vendor = info.value("gl_vendor", "");
    e.gl_renderer = info.value("gl_renderer", "");
    e.gl_version = info.value("gl_version", "");
    e.glsl_version = info.value("glsl_version", "");
    e.extensions = info.value("extensions", std::vector<std::string>{});
    e.limits = info.value("limits", nlohmann::json::object());
    e.host = hostName();
    e.glassay_version = kVersion;
    e.started = isoNowUtc();
    return e;
}

class SuiteRun {
  public:
    SuiteRun(const RunOptions& o, std::vector<const Case*> cases)
        : opt_(o),
          cases_(std::move(cases)),
          results_(cases_.size()),
          slots_(static_cast<std::size_t>(std::max(1, std::min<int>(o.jobs, cases_.size())))),
          progress_(stdout, isatty(STDOUT_FILENO), cases_.size()),
          command_(workerCommand(o.backend, o.settings)) {}

    int run(std::unique_ptr<WorkerProcess> firstWorker, const nlohmann::json& info) {
        run_.environment = environmentFrom(info);
        slots_[0].proc = std::move(firstWorker);
        writeResults();
        while (finished_ < cases_.size() && !gInterrupted) {
            dispatch();
            waitAndCollect();
        }
        for (Slot& s : slots_) s.proc.reset();
        const bool interrupted = finished_ < cases_.size();
        writeResults();
        reports::writeHtml(opt_.settings.outDir, run_);
        reports::writeJunit(opt_.settings.outDir, run_);
        progress_.summary(run_, (opt_.settings.outDir / "index.html").string(), interrupted);
        if (interrupted) return 130;
        for (const reports::CaseResult& r : run_.cases)
            if (reports::isFailure(r.status)) return 1;
        return 0;
    }

  private:
    struct Slot {
        std::unique_ptr<WorkerProcess> proc;
        std::optional<std::size_t> running;  // index into cases_
        Clock::time_point deadline;
    };

    void dispatch() {
        for (Slot& s : slots_) {
            if (s.running || next_ >= cases_.size()) continue;
            if (!s.proc) s.proc = std::make_unique<WorkerProcess>(command_);
            const std::size_t i = next_++;
            s.running = i;
            s.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(opt_.timeoutS));
            s.proc->clearOutputTail();
            progress_.started(cases_[i]->info.id);
            // A failed send means the worker is already gone; the pipe's EOF charges the case.
            s.proc->send("run " + cases_[i]->info.id);
        }
    }

    void waitAndCollect() {
        std::vector<pollfd> fds;
        auto wait = std::chrono::milliseconds(1000);
        for (Slot& s : slots_) {
            if (!s.proc) continue;
            fds.push_back({s.proc->resultFd(), POLLIN, 0});
            if (!s.proc->outputEof()) fds.push_back({s.proc->outputFd(), POLLIN, 0});
            if (s.running) {
                auto left = std::chrono::duration_cast<std::chrono::milliseconds>(s.deadline -
                                                                                  Clock::now());
                wait = std::max(std::chrono::milliseconds(0), std::min(wait, left));
            }
        }
        poll(fds.data(), fds.size(), static_cast<int>(wait.count()) + 1);
        for (Slot& s : slots_) collect(s);
    }

    void collect(Slot& s) {
        if (!s.proc) return;
        s.proc->readOutput();
        for (const std::string& line : s.proc->readResults()) {
            if (!s.running) continue;
            auto j = nlohmann::json::parse(line, nullptr, false);
            if (j.is_discarded() || !j.contains("result")) {
                finish(s, died(s, reports::Status::Crash,
                               "the worker answered with something that is not a result: " +
                                   line.substr(0, 200)));
                continue;
            }
            try {
                finish(s, reports::caseFromJson(j["result"]));
            } catch (const reports::ResultsError& e) {
                finish(s, died(s, reports::Status::Crash, e.what()));
            }
        }
        if (s.proc->resultEof()) {
            const std::string how = s.proc->kill();
            if (s.running)
                finish(s, died(s, reports::Status::Crash,
                               fmt::format("the case's process {} while running it; {}", how,
                                           tailForMessage(s.proc->outputTail()))));
            s.proc.reset();
        } else if (s.running && Clock::now() >= s.deadline) {
            s.proc->kill();
            finish(s, died(s, reports::Status::Timeout,
                           fmt::format("no result after {} s (--timeout); the case's process "
                                       "group was killed; {}",
                                       opt_.timeoutS, tailForMessage(s.proc->outputTail()))));
            s.proc.reset();
        }
    }

    // A result for the running case that the worker could not report itself.
    reports::CaseResult died(Slot& s, reports::Status status, std::string message) {
        const Case& c = *cases_[*s.running];
        reports::CaseResult r;
        r.id = c.info.id;
        r.feature = c.feature();
        r.description = c.info.description;
        r.status = status;
        r.message = std::move(message);
        r.duration_s =
            opt_.timeoutS - std::chrono::duration<double>(s.deadline - Clock::now()).count();
        const std::string& tail = s.proc->outputTail();
        if (!tail.empty()) {
            const std::string rel = "cases/" + c.info.id + "/output.txt";
            std::filesystem::create_directories(opt_.settings.outDir / "cases" / c.info.id);
            reports::writeFileAtomically(opt_.settings.outDir / rel, tail);
            r.artifacts["output"] = rel;
        }
        return r;
    }

    void finish(Slot& s, reports::CaseResult r) {
        const std::size_t i = *s.running;
        s.running.reset();
        if (r.id != cases_[i]->info.id) {
            r = died(s, reports::Status::Crash,
                     "the worker reported case '" + r.id + "' while running '" +
                         cases_[i]->info.id + "'");
        }
        progress_.finished(r);
        results_[i] = std::move(r);
        ++finished_;
        writeResults();
    }

    void writeResults() {
        run_.cases.clear();
        for (const auto& r : results_)
            if (r) run_.cases.push_back(*r);
        run_.environment.duration_s =
            std::chrono::duration<double>(Clock::now() - started_).count();
        reports::writeResultsJson(opt_.settings.outDir, run_);
    }

    const RunOptions& opt_;
    std::vector<const Case*> cases_;
    std::vector<std::optional<reports::CaseResult>> results_;  // in registry order
    std::vector<Slot> slots_;
    Progress progress_;
    std::vector<std::string> command_;
    reports::RunResults run_;
    std::size_t next_ = 0, finished_ = 0;
    Clock::time_point started_ = Clock::now();
};

std::unique_ptr<WorkerProcess> startProbe(const backend::Options& b, const CaseSettings& s,
                                          double timeoutS, nlohmann::json& info) {
    auto w = std::make_unique<WorkerProcess>(workerCommand(b, s));
    std::string why;
    w->send("info");
    auto reply = awaitReply(*w, timeoutS, why);
    if (!reply) {
        throw NoContextError(
            fmt::format("no context could be created on backend {}: the "
                        "process creating it {}; {}",
                        b.name, why, tailForMessage(w->outputTail())));
    }
    if (reply->contains("error")) {
        const std::string err = (*reply)["error"].get<std::string>();
        if (err.rfind("usage: ", 0) == 0) throw UsageError(err.substr(7));
        throw NoContextError("no context could be created on backend " + b.name + ": " + err);
    }
    info = (*reply)["info"];
    return w;
}

}  // namespace

std::vector<std::string> workerCommand(const backend::Options& b, const CaseSettings& s) {
    std::vector<std::string> argv = {
        selfExe(), "worker",          "--backend", b.name,
        "--out",   s.outDir.string(), "--size",    fmt::format("{}x{}", s.width, s.height)};
    if (b.device) {
        argv.push_back("--device");
        argv.push_back(std::to_string(*b.device));
    }
    return argv;
}

nlohmann::json probeContext(const backend::Options& backend, double timeoutS) {
    nlohmann::json info;
    InterruptGuard guard;
    startProbe(backend, CaseSettings{}, timeoutS, info);
    return info;
}

int runSuite(const RunOptions& o, const Registry& registry) {
    std::vector<const Case*> cases = registry.select(o.filters);
    if (cases.empty()) {
        std::string globs;
        for (const std::string& f : o.filters) globs += (globs.empty() ? "" : " ") + f;
        throw UsageError("no case matches --filter " + globs);
    }
    std::error_code ec;
    std::filesystem::create_directories(o.settings.outDir, ec);
    if (ec || !std::filesystem::is_directory(o.settings.outDir))
        throw UsageError("--out " + o.settings.outDir.string() + ": cannot create directory" +
                         (ec ? ": " + ec.message() : ""));
    InterruptGuard guard;
    nlohmann::json info;
    auto first = startProbe(o.backend, o.settings, o.timeoutS, info);
    return SuiteRun(o, std::move(cases)).run(std::move(first), info);
}

}  // namespace glassay::runner
