#pragma once
// Words the reports share about the gate's statuses, so index.html, junit.xml and compare say
// the same thing about a case.
#include <string>
#include <string_view>

#include "reports/results.hpp"

namespace glassay::reports {

// expected_fail, unexpected_pass, known_flake and flake: only the gate gives them.
bool isGateStatus(Status s);
// flake and known_flake: failures that did not fail the gate and must not be forgotten.
bool isFlaky(Status s);

// Why the case does or does not fail the gate: c.gate, or for results written without a gate
// (or a runner that left it empty) a sentence derived from the status alone.
std::string gateSentence(const CaseResult& c);

// The first line of a message, without a trailing carriage return.
std::string_view firstLine(std::string_view s);

}  // namespace glassay::reports
