#pragma once
// The gate's reading of a case's rules (rows "<id>@<rule>", reports/rules.hpp) and of its
// quality against an earlier run (`run --against`). A rule the baseline lists is judged like a
// case; a failing rule it does not list is unexpected, except where the baseline lists the case
// alone, with the outcome it had: a line written before its rules were rows covers them all.
#include <filesystem>
#include <map>
#include <string>

#include "reports/results.hpp"

namespace glassay::gate {

struct GateSetup;

// An earlier run of the same suite: its cases by id.
struct Against {
    std::string path;
    std::map<std::string, reports::CaseResult> cases;
    static Against read(const std::filesystem::path& file);  // throws InputError
};

// Whether a rule of `first`, a case's own result, failed where the baseline does not expect it.
bool anyRuleUnexpected(const GateSetup& g, const reports::CaseResult& first);

// Judges the rules of `r`, already judged as a case whose own outcome was `own`: each rule gets
// the gate's reading, and a rule that fails the gate fails the case.
void judgeRules(const GateSetup& g, reports::Status own, reports::CaseResult& r);

// Against g.against: the quality metrics of `r` worse than there beyond their band, and rules
// that failed where the earlier run passed them, fail their rule and the case.
void judgeAgainst(const GateSetup& g, reports::CaseResult& r);

// Whether a rule failed in the case's own run (listed or not), not only against an earlier run:
// the rules failures.txt lists.
bool ruleFailedItself(const reports::RuleResult& rule);

}  // namespace glassay::gate
