#include "harness/runner/runner.hpp"

#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <deque>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <string_view>

#include <fmt/format.h>

#include "harness/runner/progress.hpp"
#include "harness/runner/worker_main.hpp"
#include "harness/runner/worker_process.hpp"
#include "harness/version.hpp"
#include "reports/writers.hpp"

namespace glassay::runner {

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr auto kResultsInterval = 1s;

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

double secondsSince(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

// Starts workers the way the run asked for, and notes how long each took to come up.
class Launcher {
  public:
    Launcher(const backend::Options& b, const CaseSettings& s, const Registry& registry,
             WorkerSpawn spawn, RunStats* stats)
        : spawn_(spawn), stats_(stats), registry_(registry) {
        workerArgs_.backend = b;
        workerArgs_.settings = s;
        if (spawn == WorkerSpawn::Exec) command_ = workerCommand(b, s);
        if (stats_) stats_->spawn = spawn;
    }

    struct Started {
        std::unique_ptr<WorkerProcess> proc;
        Clock::time_point at;
        int statsIndex = -1;  // into stats->workers; -1 once its start-up is noted
        double readyAt = 0;   // monotonic seconds at which its backend was open
    };

    Started start(bool probe) {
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

    // A worker's first answer carries the monotonic times at which its loop started and its
    // backend was open.
    void noteReply(Started& w, const nlohmann::json& reply) {
        if (!stats_ || w.statsIndex < 0) return;
        WorkerStartup& st = stats_->workers[static_cast<std::size_t>(w.statsIndex)];
        st.first_reply_s = secondsSince(w.at);
        w.statsIndex = -1;
        if (!reply.contains("worker")) return;
        const double at = std::chrono::duration<double>(w.at.time_since_epoch()).count();
        const double entered = reply["worker"].value("entered_ns", 0.0) * 1e-9;
        const double ready = reply["worker"].value("ready_ns", 0.0) * 1e-9;
        st.to_main_s = entered - at;
        st.backend_s = ready - entered;
        w.readyAt = ready;
    }

  private:
    WorkerSpawn spawn_;
    RunStats* stats_;
    const Registry& registry_;
    WorkerArgs workerArgs_;
    std::vector<std::string> command_;
};

reports::CaseResult blankResult(const Case& c) {
    reports::CaseResult r;
    r.id = c.info.id;
    r.feature = c.feature();
    r.description = c.info.description;
    return r;
}

class SuiteRun {
  public:
    SuiteRun(const RunOptions& o, std::vector<const Case*> cases, Launcher& launcher)
        : opt_(o),
          launcher_(launcher),
          cases_(std::move(cases)),
          attempts_(cases_.size()),
          results_(cases_.size()),
          slots_(static_cast<std::size_t>(
              std::max(1, std::min<int>(o.jobs, static_cast<int>(cases_.size()))))),
          progress_(o.quiet ? nullptr : stdout, isatty(STDOUT_FILENO), cases_.size()) {}

    int run(Launcher::Started firstWorker, const nlohmann::json& info, nlohmann::json gate) {
        run_.environment = environmentFrom(info);
        run_.gate = std::move(gate);
        run_.images = std::string(toString(opt_.settings.images));
        slots_[0].worker = std::move(firstWorker);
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
            // Idle workers get their next case before results.json is rewritten, so that the
            // rewrite overlaps their work. It serializes every result and fsyncs twice (about
            // 20 ms on a virtual disk): at most once per kResultsInterval while cases finish, and
            // always at the end, also when interrupted.
            dispatch();
            if (resultsChanged_ && Clock::now() - lastWrite_ >= kResultsInterval) writeResults();
        }
        for (Slot& s : slots_) retire(s);
        const bool interrupted = finished_ < cases_.size();
        writeResults();
        const auto reportsStart = Clock::now();
        reports::writeFileAtomically(opt_.settings.outDir / "failures.txt",
                                     gate::failuresTxt(run_));
        reports::writeHtml(opt_.settings.outDir, run_);
        reports::writeJunit(opt_.settings.outDir, run_);
        if (opt_.stats) opt_.stats->final_reports_s = secondsSince(reportsStart);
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
        Launcher::Started worker;
        std::optional<Work> running;
        bool used = false;  // has run a case: a retry needs a process that has not
        Clock::time_point deadline;
        Clock::time_point sent;  // when the running case was asked for
        nlohmann::json harness;  // the worker's split of the running case's time
    };

    void dispatch() {
        for (Slot& s : slots_) {
            if (s.running || pending_.empty()) continue;
            const Work w = pending_.front();
            pending_.pop_front();
            if (w.attempt > 1 && s.used) retire(s);  // retries run in a fresh process
            if (!s.worker.proc) {
                s.worker = launcher_.start(false);
                s.used = false;
            }
            s.running = w;
            s.used = true;
            s.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(opt_.timeoutS));
            s.worker.proc->clearOutputTail();
            const std::string& id = cases_[w.index]->info.id;
            progress_.started(id);
            s.sent = Clock::now();
            s.harness = nullptr;
            // A failed send means the worker is already gone; the pipe's EOF charges the case.
            s.worker.proc->send(fmt::format("run {} {}", id, w.attempt));
        }
    }

    void waitAndCollect() {
        std::vector<pollfd> fds;
        auto wait = std::chrono::milliseconds(1000);
        for (Slot& s : slots_) {
            if (!s.worker.proc) continue;
            fds.push_back({s.worker.proc->resultFd(), POLLIN, 0});
            if (!s.worker.proc->outputEof()) fds.push_back({s.worker.proc->outputFd(), POLLIN, 0});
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
        if (!s.worker.proc) return;
        WorkerProcess& proc = *s.worker.proc;
        proc.readOutput();
        for (const std::string& line : proc.readResults()) {
            if (!s.running) continue;
            auto j = nlohmann::json::parse(line, nullptr, false);
            if (!j.is_discarded()) {
                launcher_.noteReply(s.worker, j);
                if (j.contains("harness")) s.harness = j["harness"];
            }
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
        if (proc.resultEof()) {
            const std::string how = proc.kill();
            if (s.running)
                attemptDone(s, died(s, reports::Status::Crash,
                                    fmt::format("the case's process {} while running it; {}", how,
                                                tailForMessage(proc.outputTail()))));
            retire(s);
        } else if (s.running && Clock::now() >= s.deadline) {
            proc.kill();
            attemptDone(s, died(s, reports::Status::Timeout,
                                fmt::format("no result after {} s (--timeout); the case's "
                                            "process group was killed; {}",
                                            opt_.timeoutS, tailForMessage(proc.outputTail()))));
            retire(s);
        }
    }

    // Ends the slot's worker (an idle one is killed: it holds no case) and notes its peak memory.
    void retire(Slot& s) {
        if (!s.worker.proc) return;
        s.worker.proc->kill();
        if (opt_.stats)
            opt_.stats->worker_max_rss_kib =
                std::max(opt_.stats->worker_max_rss_kib, s.worker.proc->maxRssKiB());
        s.worker.proc.reset();
    }

    // A result for the running case that the worker could not report itself.
    reports::CaseResult died(Slot& s, reports::Status status, std::string message) {
        const Work w = *s.running;
        reports::CaseResult r = blankResult(*cases_[w.index]);
        r.status = status;
        r.message = std::move(message);
        r.duration_s =
            opt_.timeoutS - std::chrono::duration<double>(s.deadline - Clock::now()).count();
        const std::string& tail = s.worker.proc->outputTail();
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
        if (opt_.stats) noteCost(s, w, r);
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

    void noteCost(const Slot& s, const Work& w, const reports::CaseResult& r) {
        CaseCost c;
        c.id = r.id;
        c.attempt = w.attempt;
        // A fresh worker's first request waits for its start-up, which is counted apart.
        const double sent = std::max(
            std::chrono::duration<double>(s.sent.time_since_epoch()).count(), s.worker.readyAt);
        const double now = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
        c.roundtrip_s = now - sent;
        c.finished_at_s = secondsSince(started_);
        if (s.harness.is_object()) {
            c.harness.clean_s = s.harness.value("clean_s", 0.0);
            c.harness.context_s = s.harness.value("context_s", 0.0);
            c.harness.fbo_s = s.harness.value("fbo_s", 0.0);
            c.harness.body_s = s.harness.value("body_s", 0.0);
            c.harness.teardown_s = s.harness.value("teardown_s", 0.0);
            c.harness.memo_hits = s.harness.value("memo_hits", 0);
            c.harness.memo_misses = s.harness.value("memo_misses", 0);
            if (s.harness.contains("received_ns") && s.harness.contains("replied_ns")) {
                c.to_worker_s = s.harness.value("received_ns", 0.0) * 1e-9 - sent;
                c.to_runner_s = now - s.harness.value("replied_ns", 0.0) * 1e-9;
            }
        }
        opt_.stats->cases.push_back(std::move(c));
    }

    void record(std::size_t i, reports::CaseResult r) {
        progress_.finished(r);
        results_[i] = std::move(r);
        ++finished_;
        resultsChanged_ = true;
    }

    void writeResults() {
        resultsChanged_ = false;
        const auto start = Clock::now();
        lastWrite_ = start;
        run_.cases.clear();
        for (const auto& r : results_)
            if (r) run_.cases.push_back(*r);
        run_.environment.duration_s =
            std::chrono::duration<double>(Clock::now() - started_).count();
        reports::writeResultsJson(opt_.settings.outDir, run_);
        if (opt_.stats) {
            opt_.stats->results_json_s += secondsSince(start);
            ++opt_.stats->results_json_writes;
        }
    }

    const RunOptions& opt_;
    Launcher& launcher_;
    std::vector<const Case*> cases_;
    std::vector<std::vector<reports::CaseResult>> attempts_;   // per case, in attempt order
    std::vector<std::optional<reports::CaseResult>> results_;  // final, in registry order
    std::deque<Work> pending_;                                 // retries go to the front
    std::vector<Slot> slots_;
    Progress progress_;
    reports::RunResults run_;
    std::size_t finished_ = 0;
    bool resultsChanged_ = false;  // a case finished since results.json was last written
    Clock::time_point lastWrite_;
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

Launcher::Started startProbe(Launcher& launcher, const backend::Options& b, double timeoutS,
                             nlohmann::json& info) {
    Launcher::Started started = launcher.start(true);
    WorkerProcess* w = started.proc.get();
    std::string why;
    w->send("info");
    auto reply = awaitReply(*w, timeoutS, why);
    if (reply) launcher.noteReply(started, *reply);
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

}  // namespace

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

nlohmann::json probeContext(const backend::Options& backend, double timeoutS,
                            std::optional<WorkerSpawn> spawn) {
    nlohmann::json info;
    InterruptGuard guard;
    const Registry none;  // `info` runs no case
    Launcher launcher(backend, CaseSettings{}, none, chooseSpawn(spawn), nullptr);
    startProbe(launcher, backend, timeoutS, info);
    return info;
}

int runSuite(const RunOptions& o, const Registry& registry) {
    const auto start = Clock::now();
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
    if (o.settings.images != ImagePolicy::None) loadPngCodecForWorkers();
    InterruptGuard guard;
    nlohmann::json info;
    Launcher launcher(o.backend, o.settings, registry, chooseSpawn(o.spawn), o.stats);
    const auto probeStart = Clock::now();
    auto first = startProbe(launcher, o.backend, o.timeoutS, info);
    if (o.stats) o.stats->probe_s = secondsSince(probeStart);
    const int rc =
        SuiteRun(o, std::move(cases), launcher).run(std::move(first), info, std::move(gate));
    if (o.stats) o.stats->wall_s = secondsSince(start);
    return rc;
}

}  // namespace glassay::runner
