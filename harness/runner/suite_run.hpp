#pragma once
// One `glassay run` once its first worker is up: cases dispatched to up to --jobs workers, their
// answers collected, crashes and timeouts charged to the case that caused them, retries in fresh
// processes, and results.json rewritten as cases finish. Internal to the runner.
#include <cstddef>
#include <deque>
#include <map>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/runner/launcher.hpp"
#include "harness/runner/progress.hpp"
#include "harness/runner/runner.hpp"
#include "reports/results.hpp"

namespace glassay::runner {

class SuiteRun {
  public:
    SuiteRun(const RunOptions& o, std::vector<const Case*> cases, Launcher& launcher);

    // Runs every case, writes the reports and returns runSuite's exit code.
    // The cases of `unavailable` APIs are skipped with the reason given.
    int run(Launcher::Started firstWorker, reports::Environment environment, nlohmann::json gate,
            std::map<ClientApi, std::string> unavailable = {});
    // Cases of an earlier run in the same directory, kept in its reports unless this run has
    // them too.
    void keepEarlierResults(std::vector<reports::CaseResult> earlier);

    // This many cases in a row whose own run timed out look like a wedged driver: timeouts are
    // retried no more, each retry would wait the whole --timeout again.
    static constexpr int kTimeoutsInARow = 3;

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

    void queueCases(const std::map<ClientApi, std::string>& unavailable);
    void writeFinalReports(bool interrupted);
    int exitCode(bool interrupted) const;

    void dispatch();
    void dispatchTo(Slot& s);
    void waitAndCollect();
    void collect(Slot& s);
    void collectLine(Slot& s, const std::string& line);
    void retire(Slot& s);

    reports::CaseResult died(Slot& s, reports::Status status, std::string message);
    void attemptDone(Slot& s, reports::CaseResult r);
    void noteCost(const Slot& s, const Work& w, const reports::CaseResult& r);
    void record(std::size_t i, reports::CaseResult r);
    void noteFirstAttempt(const Work& w, const reports::CaseResult& r);
    void writeResults();

    const RunOptions& opt_;
    Launcher& launcher_;
    std::vector<const Case*> cases_;
    std::vector<std::vector<reports::CaseResult>> attempts_;   // per case, in attempt order
    std::vector<std::optional<reports::CaseResult>> results_;  // final, in registry order
    std::deque<Work> pending_;                                 // retries go to the front
    std::vector<Slot> slots_;
    Progress progress_;
    reports::RunResults run_;
    std::vector<reports::CaseResult> earlier_;
    std::size_t finished_ = 0;
    bool stopped_ = false;  // by the observer
    int timeoutsInARow_ = 0;
    std::string timeoutRetriesStoppedAt_;  // the case after which timeouts were not retried
    bool resultsChanged_ = false;          // a case finished since results.json was last written
    Clock::time_point lastWrite_;
    Clock::time_point started_ = Clock::now();
};

}  // namespace glassay::runner
