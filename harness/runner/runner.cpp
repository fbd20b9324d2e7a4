#include "harness/runner/runner.hpp"

#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <ctime>
#include <deque>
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

reports::CaseResult blankResult(const Case& c) {
    reports::CaseResult r;
    r.id = c.info.id;
    r.feature = c.feature();
    r.description = c.info.description;
    return r;
}

class SuiteRun {
  public:
    SuiteRun(const RunOptions& o, std::vector<const Case*> cases)
        : opt_(o),
          cases_(std::move(cases)),
          attempts_(cases_.size()),
          results_(cases_.size()),
          slots_(static_cast<std::size_t>(
              std::max(1, std::min<int>(o.jobs, static_cast<int>(cases_.size()))))),
          progress_(stdout, isatty(STDOUT_FILENO), cases_.size()),
          command_(workerCommand(o.backend, o.settings)) {}

    int run(std::unique_ptr<WorkerProcess> firstWorker, const nlohmann::json& info,
            nlohmann::json gate) {
        run_.environment = environmentFrom(info);
        run_.gate = std::move(gate);
        slots_[0].proc = std::move(firstWorker);
        for (std::size_t i = 0; i < cases_.size(); ++i) {
            const auto* skip =
                opt_.gate.skips ? opt_.gate.skips->match(cases_[i]->info.id) : nullptr;
            if (skip)
                record(i, gate::skippedByList(*skip, blankResult(*cases_[i])));
            else
                pending_.push_back({i, 1});
        }
        writeResults();
        while (finished_ < cases_.size() && !gInterrupted) {
            dispatch();
            waitAndCollect();
        }
        for (Slot& s : slots_) s.proc.reset();
        const bool interrupted = finished_ < cases_.size();
        writeResults();
        reports::writeFileAtomically(opt_.settings.outDir / "failures.txt",
                                     gate::failuresTxt(run_));
        reports::writeHtml(opt_.settings.outDir, run_);
        reports::writeJunit(opt_.settings.outDir, run_);
        progress_.summary(run_, (opt_.settings.outDir / "index.html").string(), interrupted);
        if (interrupted) return 130;
        for (const reports::CaseResult& r : run_.cases)
            if (reports::isFailure(r.status)) return 1;
        return 0;
    }

  private:
    struct Work {
        std::size_t index;  // into cases_
        int attempt;        // 1 for the case's own run
    };
    struct Slot {
        std::unique_ptr<WorkerProcess> proc;
        std::optional<Work> running;
        bool used = false;  // has run a case: a retry needs a process that has not
        Clock::time_point deadline;
    };

    void dispatch() {
        for (Slot& s : slots_) {
            if (s.running || pending_.empty()) continue;
            const Work w = pending_.front();
            pending_.pop_front();
            if (w.attempt > 1 && s.used) s.proc.reset();  // retries run in a fresh process
            if (!s.proc) {
                s.proc = std::make_unique<WorkerProcess>(command_);
                s.used = false;
            }
            s.running = w;
            s.used = true;
            s.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(opt_.timeoutS));
            s.proc->clearOutputTail();
            const std::string& id = cases_[w.index]->info.id;
            progress_.started(id);
            // A failed send means the worker is already gone; the pipe's EOF charges the case.
            s.proc->send(fmt::format("run {} {}", id, w.attempt));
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
                attemptDone(s, died(s, reports::Status::Crash,
                                    "the worker answered with something that is not a result: " +
                                        line.substr(0, 200)));
                continue;
            }
            try {
                attemptDone(s, reports::caseFromJson(j["result"]));
            } catch (const reports::ResultsError& e) {
                attemptDone(s, died(s, reports::Status::Crash, e.what()));
            }
        }
        if (s.proc->resultEof()) {
            const std::string how = s.proc->kill();
            if (s.running)
                attemptDone(s, died(s, reports::Status::Crash,
                                    fmt::format("the case's process {} while running it; {}", how,
                                                tailForMessage(s.proc->outputTail()))));
            s.proc.reset();
        } else if (s.running && Clock::now() >= s.deadline) {
            s.proc->kill();
            attemptDone(s, died(s, reports::Status::Timeout,
                                fmt::format("no result after {} s (--timeout); the case's "
                                            "process group was killed; {}",
                                            opt_.timeoutS, tailForMessage(s.proc->outputTail()))));
            s.proc.reset();
        }
    }

    // A result for the running case that the worker could not report itself.
    reports::CaseResult died(Slot& s, reports::Status status, std::string message) {
        const Work w = *s.running;
        reports::CaseResult r = blankResult(*cases_[w.index]);
        r.status = status;
        r.message = std::move(message);
        r.duration_s =
            opt_.timeoutS - std::chrono::duration<double>(s.deadline - Clock::now()).count();
        const std::string& tail = s.proc->outputTail();
        if (!tail.empty()) {
            const std::string dir =
                "cases/" + r.id + (w.attempt > 1 ? "/attempt-" + std::to_string(w.attempt) : "");
            std::filesystem::create_directories(opt_.settings.outDir / dir);
            reports::writeFileAtomically(opt_.settings.outDir / dir / "output.txt", tail);
            r.artifacts["output"] = dir + "/output.txt";
        }
        return r;
    }

    void attemptDone(Slot& s, reports::CaseResult r) {
        const Work w = *s.running;
        s.running.reset();
        if (r.id != cases_[w.index]->info.id) {
            s.running = w;
            r = died(s, reports::Status::Crash,
                     "the worker reported case '" + r.id + "' while running '" +
                         cases_[w.index]->info.id + "'");
            s.running.reset();
        }
        std::vector<reports::CaseResult>& attempts = attempts_[w.index];
        attempts.push_back(std::move(r));
        if (gate::wantsRetry(opt_.gate, attempts)) {
            pending_.push_front({w.index, w.attempt + 1});
            return;
        }
        record(w.index, gate::judge(opt_.gate, attempts));
    }

    void record(std::size_t i, reports::CaseResult r) {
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
    std::vector<std::vector<reports::CaseResult>> attempts_;   // per case, in attempt order
    std::vector<std::optional<reports::CaseResult>> results_;  // final, in registry order
    std::deque<Work> pending_;                                 // retries go to the front
    std::vector<Slot> slots_;
    Progress progress_;
    std::vector<std::string> command_;
    reports::RunResults run_;
    std::size_t finished_ = 0;
    Clock::time_point started_ = Clock::now();
};

nlohmann::json describeGate(const RunOptions& o, const Registry& registry) {
    nlohmann::json g = nlohmann::json::object();
    if (o.gate.baseline) g["baseline"] = o.gate.baselinePath;
    if (o.gate.skips) g["skips"] = o.gate.skipsPath;
    if (o.gate.flakes) g["flakes"] = o.gate.flakesPath;
    g["retries"] = o.gate.retries;
    if (o.shard) g["shard"] = o.shard->text();
    std::vector<std::string> ids;
    for (const Case& c : registry.all()) ids.push_back(c.info.id);
    g["stale"] = gate::staleEntries(o.gate, ids);
    return g;
}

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
    if (o.shard) cases = o.shard->pick(cases);
    nlohmann::json gate = describeGate(o, registry);
    for (const auto& stale : gate["stale"])
        std::printf("glassay: stale baseline line, no such case: %s\n",
                    stale.get<std::string>().c_str());
    InterruptGuard guard;
    nlohmann::json info;
    auto first = startProbe(o.backend, o.settings, o.timeoutS, info);
    return SuiteRun(o, std::move(cases)).run(std::move(first), info, std::move(gate));
}

}  // namespace glassay::runner
