#pragma once
// A case's verdict split by the independent rules it checks, and the quality metrics whose
// worsening between two runs is a regression of their rule. Pure C++ (schema glassay.results.v1:
// "rules", "quality" and "regressions" of a case; files written before them lack the fields).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glassay::reports {

enum class Status;

// One rule of a case. Its row is "<case id>@<name>" in results.csv, failures.txt and baselines
// (deqp-runner's form for piglit subtests), so the name is [a-z0-9_]+ and public like an id.
struct RuleResult {
    std::string name;
    Status status;  // the case's own outcome for this rule; after the gate, the gate's reading
    std::string message;
    std::string baseline;  // the baseline line it matched, as CaseResult::baseline
    std::string gate;      // why it does or does not fail the gate
};

// Whether a name can follow "@": letters, digits and '_' only, not empty.
bool validRuleName(std::string_view name);
// "<case id>@<rule>"
std::string ruleId(std::string_view caseId, std::string_view rule);

enum class Better { Lower, Higher };
std::string_view toString(Better b);  // "lower", "higher"
std::optional<Better> betterFromString(std::string_view s);

// What a case declares of one of its metrics: which way is better, and the noise band, in the
// metric's own units, within which two runs count as alike (the case states where it comes from).
struct QualityMetric {
    std::string rule;  // the rule it measures; empty: the case as a whole
    Better better = Better::Lower;
    double band = 0;
};

// A metric that moved the wrong way by more than its band between an old run and a new one.
struct QualityRegression {
    std::string metric, rule;
    Better better = Better::Lower;
    double band = 0, oldValue = 0, newValue = 0;
    // "rms_error_k16_aniso16 8.40, was 0.47 (lower is better; noise band 1)"
    std::string describe() const;
};

// The regression of one metric, when `newValue` is worse than `oldValue` by more than the band.
// A value that became NaN is always worse; one that was NaN and no longer is never is.
std::optional<QualityRegression> qualityRegression(const std::string& metric,
                                                   const QualityMetric& q, double oldValue,
                                                   double newValue);

}  // namespace glassay::reports
