#pragma once
// Words the reports share about the gate's statuses, so index.html, junit.xml and compare say
// the same thing about a case.
#include <string>
#include <string_view>
#include <vector>

#include "reports/results.hpp"

namespace glassay::reports {

// expected_fail, unexpected_pass, known_flake and flake: only the gate gives them.
bool isGateStatus(Status s);
// flake and known_flake: failures that did not fail the gate and must not be forgotten.
bool isFlaky(Status s);

// Why the case does or does not fail the gate: c.gate, or for results written without a gate
// (or a runner that left it empty) a sentence derived from the status alone.
std::string gateSentence(const CaseResult& c);

// The rules of a case that fail the gate (isFailure of the gate's reading), in the case's order.
std::vector<const RuleResult*> failingRules(const CaseResult& c);
// The row a quality regression belongs to: "<case>@<rule>", or the case's id for a metric of
// the case as a whole.
std::string regressionRow(std::string_view caseId, const QualityRegression& q);
// Whether anything of the case fails the gate: its status, one of its rules or a quality
// regression (the gate fails the case for the last two as well; this holds without it too).
bool failsGate(const CaseResult& c);

// "2 failing rules and 1 quality regression" over the whole run, or "" when it has neither.
std::string insideCounts(const RunResults& r);

// Whether the case ran more than once and every attempt ended with the same status and message:
// then the reports say so once ("3 attempts, identical") instead of repeating the message.
bool attemptsIdentical(const std::vector<Attempt>& attempts);

// "3 attempts, identical: fail, 1.00 s to 1.50 s each", and the attempts' message when its first
// line is not the case's own (which the reader has just seen). Only for attemptsIdentical.
std::string identicalAttemptsLine(const CaseResult& c);

// One sentence that says what to look at first in a run, computed from its results: crashes and
// timeouts (they hide whatever the case would have found), then the other unexpected results
// (counting the rules that fail the gate and the quality regressions, and naming the start
// case's first one: "start with <id>@<rule>, <metric> 8.4, was 0.47 (...)"), then flakes, then
// warnings; or that everything passes. `lead` + `caseId` + `detail` is the sentence; caseId
// names the case to start with (the first of its group in report order) and is empty when there
// is none, so that a page can link it.
struct FirstLook {
    std::string lead, caseId, detail;
    Status status = Status::Pass;  // the status of the group the sentence speaks of
    std::string text() const { return lead + caseId + detail; }
};
FirstLook firstLook(const RunResults& r);

// The first line of a message, without a trailing carriage return.
std::string_view firstLine(std::string_view s);

}  // namespace glassay::reports
