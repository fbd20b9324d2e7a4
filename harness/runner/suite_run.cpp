#include "harness/runner/suite_run.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "harness/runner/interrupt.hpp"
#include "reports/deqp_csv.hpp"
#include "reports/writers.hpp"

namespace glassay::runner {

namespace {

using namespace std::chrono_literals;

constexpr auto kResultsInterval = 1s;

reports::CaseResult blankResult(const Case& c) {
    reports::CaseResult r;
    r.id = c.info.id;
    r.api = std::string(toString(c.info.api));
    r.feature = c.feature();
    r.description = c.info.description;
    return r;
}

}  // namespace

SuiteRun::SuiteRun(const RunOptions& o, std::vector<const Case*> cases, Launcher& launcher)
    : opt_(o),
      launcher_(launcher),
      cases_(std::move(cases)),
      attempts_(cases_.size()),
      results_(cases_.size()),
      slots_(static_cast<std::size_t>(
          std::max(1, std::min<int>(o.jobs, static_cast<int>(cases_.size()))))),
      progress_(o.quiet ? nullptr : stdout, isatty(STDOUT_FILENO), cases_.size()) {}

int SuiteRun::run(Launcher::Started firstWorker, reports::Environment environment,
                  nlohmann::json gate, std::map<ClientApi, std::string> unavailable) {
    run_.environment = std::move(environment);
    run_.gate = std::move(gate);
    run_.images = std::string(toString(opt_.settings.images));
    slots_[0].worker = std::move(firstWorker);
    queueCases(unavailable);
    writeResults();
    while (finished_ < cases_.size() && !interrupted() && !stopped_) {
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
    const bool wasInterrupted = finished_ < cases_.size() && !stopped_;
    if (!timeoutRetriesStoppedAt_.empty())
        run_.gate["timeout_retries_stopped_at"] = timeoutRetriesStoppedAt_;
    writeResults();
    writeFinalReports(wasInterrupted);
    if (stopped_) return kExitStopped;
    return exitCode(wasInterrupted);
}

void SuiteRun::keepEarlierResults(std::vector<reports::CaseResult> earlier) {
    std::erase_if(earlier, [&](const reports::CaseResult& e) {
        return std::any_of(cases_.begin(), cases_.end(),
                           [&](const Case* c) { return c->info.id == e.id; });
    });
    earlier_ = std::move(earlier);
}

// Cases the skips list names, and those of an API without a context, are recorded at once; the
// others wait for a worker.
void SuiteRun::queueCases(const std::map<ClientApi, std::string>& unavailable) {
    for (std::size_t i = 0; i < cases_.size(); ++i) {
        const auto* skip = opt_.gate.skips ? opt_.gate.skips->match(cases_[i]->info.id) : nullptr;
        if (auto why = unavailable.find(cases_[i]->info.api); why != unavailable.end()) {
            reports::CaseResult r = blankResult(*cases_[i]);
            r.status = reports::Status::Skip;
            r.message = std::string(toString(why->first)) + ": " + why->second;
            record(i, std::move(r));
        } else if (skip)
            record(i, gate::skippedByList(*skip, blankResult(*cases_[i])));
        else
            pending_.push_back({i, 1});
    }
}

void SuiteRun::writeFinalReports(bool interrupted) {
    const auto reportsStart = Clock::now();
    reports::writeFileAtomically(opt_.settings.outDir / "failures.txt", gate::failuresTxt(run_));
    reports::writeHtml(opt_.settings.outDir, run_);
    reports::writeJunit(opt_.settings.outDir, run_);
    reports::writeDeqpCsv(opt_.settings.outDir, run_);
    if (opt_.stats) opt_.stats->final_reports_s = secondsSince(reportsStart);
    if (!timeoutRetriesStoppedAt_.empty() && !opt_.quiet)
        std::printf(
            "glassay: %d cases in a row timed out, up to %s: the driver looks wedged, later "
            "timeouts were not retried\n",
            kTimeoutsInARow, timeoutRetriesStoppedAt_.c_str());
    progress_.summary(run_, (opt_.settings.outDir / "index.html").string(), interrupted);
}

int SuiteRun::exitCode(bool interrupted) const {
    if (interrupted) return 130;
    for (const reports::CaseResult& r : run_.cases)
        if (reports::isFailure(r.status)) return 1;
    return 0;
}

void SuiteRun::dispatch() {
    if (stopped_) return;
    for (Slot& s : slots_) {
        if (s.running || pending_.empty()) continue;
        dispatchTo(s);
    }
}

// Sends the next pending case to the idle slot `s`, starting a worker for it where needed.
void SuiteRun::dispatchTo(Slot& s) {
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
    if (opt_.observer && w.attempt == 1) opt_.observer->started(id);
    s.sent = Clock::now();
    s.harness = nullptr;
    // A failed send means the worker is already gone; the pipe's EOF charges the case.
    s.worker.proc->send(fmt::format("run {} {}", id, w.attempt));
}

void SuiteRun::waitAndCollect() {
    std::vector<pollfd> fds;
    auto wait = std::chrono::milliseconds(1000);
    for (Slot& s : slots_) {
        if (!s.worker.proc) continue;
        fds.push_back({s.worker.proc->resultFd(), POLLIN, 0});
        if (!s.worker.proc->outputEof()) fds.push_back({s.worker.proc->outputFd(), POLLIN, 0});
        if (s.running) {
            auto left =
                std::chrono::duration_cast<std::chrono::milliseconds>(s.deadline - Clock::now());
            wait = std::max(std::chrono::milliseconds(0), std::min(wait, left));
        }
    }
    poll(fds.data(), fds.size(), static_cast<int>(wait.count()) + 1);
    for (Slot& s : slots_) collect(s);
}

void SuiteRun::collect(Slot& s) {
    if (!s.worker.proc) return;
    WorkerProcess& proc = *s.worker.proc;
    proc.readOutput();
    for (const std::string& line : proc.readResults()) collectLine(s, line);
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

// One answer of the slot's worker: the running case's result, or a crash when it is none.
void SuiteRun::collectLine(Slot& s, const std::string& line) {
    if (!s.running) return;
    auto j = nlohmann::json::parse(line, nullptr, false);
    if (!j.is_discarded()) {
        launcher_.noteReply(s.worker, j);
        if (j.contains("harness")) s.harness = j["harness"];
    }
    if (j.is_discarded() || !j.contains("result")) {
        attemptDone(s, died(s, reports::Status::Crash,
                            "the worker answered with something that is not a result: " +
                                line.substr(0, 200)));
        return;
    }
    try {
        attemptDone(s, reports::caseFromJson(j["result"]));
    } catch (const reports::ResultsError& e) {
        attemptDone(s, died(s, reports::Status::Crash, e.what()));
    }
}

// Ends the slot's worker (an idle one is killed: it holds no case) and notes its peak memory.
void SuiteRun::retire(Slot& s) {
    if (!s.worker.proc) return;
    s.worker.proc->kill();
    if (opt_.stats)
        opt_.stats->worker_max_rss_kib =
            std::max(opt_.stats->worker_max_rss_kib, s.worker.proc->maxRssKiB());
    s.worker.proc.reset();
}

// A result for the running case that the worker could not report itself.
reports::CaseResult SuiteRun::died(Slot& s, reports::Status status, std::string message) {
    const Work w = *s.running;
    reports::CaseResult r = blankResult(*cases_[w.index]);
    r.status = status;
    r.message = std::move(message);
    r.duration_s = opt_.timeoutS - std::chrono::duration<double>(s.deadline - Clock::now()).count();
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

void SuiteRun::attemptDone(Slot& s, reports::CaseResult r) {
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
    if (w.attempt == 1) noteFirstAttempt(w, r);
    std::vector<reports::CaseResult>& attempts = attempts_[w.index];
    attempts.push_back(std::move(r));
    const bool retryTimeouts = timeoutRetriesStoppedAt_.empty();
    if (gate::wantsRetry(opt_.gate, attempts, retryTimeouts)) {
        pending_.push_front({w.index, w.attempt + 1});
        return;
    }
    reports::CaseResult judged = gate::judge(opt_.gate, attempts);
    if (!retryTimeouts && attempts.size() == 1 && attempts[0].status == reports::Status::Timeout &&
        opt_.gate.retries > 0 && reports::isFailure(judged.status))
        judged.gate += fmt::format("; not retried: {} cases in a row timed out", kTimeoutsInARow);
    record(w.index, std::move(judged));
}

// Counts the cases in a row whose own run timed out; retries do not count, they are the same case.
void SuiteRun::noteFirstAttempt(const Work& w, const reports::CaseResult& r) {
    timeoutsInARow_ = r.status == reports::Status::Timeout ? timeoutsInARow_ + 1 : 0;
    if (timeoutsInARow_ >= kTimeoutsInARow && timeoutRetriesStoppedAt_.empty())
        timeoutRetriesStoppedAt_ = cases_[w.index]->info.id;
}

void SuiteRun::noteCost(const Slot& s, const Work& w, const reports::CaseResult& r) {
    // A fresh worker's first request waits for its start-up, which is counted apart.
    const double sent = std::max(monotonicSeconds(s.sent), s.worker.readyAt);
    const double now = monotonicSeconds(Clock::now());
    CaseCost c = caseCost(r.id, w.attempt, sent, now, s.harness);
    c.finished_at_s = secondsSince(started_);
    opt_.stats->cases.push_back(std::move(c));
}

void SuiteRun::record(std::size_t i, reports::CaseResult r) {
    progress_.finished(r);
    if (opt_.observer && opt_.observer->finished(r)) stopped_ = true;
    results_[i] = std::move(r);
    ++finished_;
    resultsChanged_ = true;
}

void SuiteRun::writeResults() {
    resultsChanged_ = false;
    const auto start = Clock::now();
    lastWrite_ = start;
    run_.cases = earlier_;
    for (const auto& r : results_)
        if (r) run_.cases.push_back(*r);
    run_.environment.duration_s = secondsSince(started_);
    reports::writeResultsJson(opt_.settings.outDir, run_);
    if (opt_.stats) {
        opt_.stats->results_json_s += secondsSince(start);
        ++opt_.stats->results_json_writes;
    }
}

}  // namespace glassay::runner
