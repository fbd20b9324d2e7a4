#pragma once
// The gate's verdict on a case: its own outcome read against the baseline, the flakes list and
// its retries.
#include <optional>
#include <string>
#include <vector>

#include "harness/gate/lists.hpp"
#include "harness/gate/rules_gate.hpp"
#include "reports/results.hpp"

namespace glassay::gate {

struct GateSetup {
    std::optional<Baseline> baseline;
    std::optional<PatternList> skips, flakes;
    std::string baselinePath, skipsPath, flakesPath;
    int retries = 2;  // extra attempts, in a fresh process, for an unexpected failure
    std::optional<Against> against;  // `run --against`: the run whose quality this one must keep
};

// Pass or warn: an outcome that passes the gate without a baseline line.
bool passed(reports::Status s);

// Whether another attempt is due after `attempts` (the first is the case's own run). A case whose
// own run timed out is retried once at most (each retry waits the whole --timeout again), and
// not at all when `retryTimeouts` is false (the run found the driver wedged).
bool wantsRetry(const GateSetup& g, const std::vector<reports::CaseResult>& attempts,
                bool retryTimeouts = true);

// The final result: the first attempt's result (its images, metrics) with the gate's status,
// the baseline line it matched, every attempt, and why it does or does not fail the gate; its
// rules judged the same way (rules_gate.hpp), and its quality against g.against.
reports::CaseResult judge(const GateSetup& g, const std::vector<reports::CaseResult>& attempts);

// A case the skips list keeps from running.
reports::CaseResult skippedByList(const PatternList::Pattern& p, reports::CaseResult base);

// DIR/failures.txt: the baseline that describes this run. Copying it over the baseline adopts
// the current state: expected failures stay, new ones are added, fixed ones are gone.
std::string failuresTxt(const reports::RunResults& run);

// Baseline lines whose id names no case at all, as "file:line id".
std::vector<std::string> staleEntries(const GateSetup& g, const std::vector<std::string>& allIds);

}  // namespace glassay::gate
