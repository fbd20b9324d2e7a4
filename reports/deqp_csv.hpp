#pragma once
// results.csv and failures.csv in deqp-runner's format, so that Mesa's CI tooling (its merge bot,
// its fails/flakes files) reads a glassay run like a deqp-runner one.
#include <filesystem>
#include <string>

#include "reports/results.hpp"

namespace glassay::reports {

// deqp-runner's name for a case's status: Pass, Fail, Warn, Skip, Crash, Timeout, ExpectedFail,
// KnownFlake, Flake, or UnexpectedImprovement(Pass|Warn) for a case the baseline lists that now
// passes (the outcome in parentheses is its first attempt's).
std::string deqpStatusName(const CaseResult& c);
// The same for a rule (its status is the gate's reading after a gate); an unexpected pass is
// UnexpectedImprovement(Pass).
std::string deqpStatusName(const RuleResult& r);

// "name,Status,seconds" for every case and, as "<case>@<rule>,Status,0.000" (deqp-runner's rows
// for piglit subtests), every rule of one; sorted by name in byte order, as deqp-runner does.
std::string deqpResultsCsv(const RunResults& run);
// "name,Status" for the cases and rules that fail the gate (isFailure), sorted the same way:
// what deqp-runner lists in its failures.csv and what a baseline (--baseline) would list.
std::string deqpFailuresCsv(const RunResults& run);

// Writes DIR/results.csv and DIR/failures.csv.
void writeDeqpCsv(const std::filesystem::path& dir, const RunResults& run);

}  // namespace glassay::reports
