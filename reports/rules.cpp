#include "reports/rules.hpp"

#include <cmath>

#include <fmt/format.h>

#include "reports/results.hpp"

namespace glassay::reports {

bool validRuleName(std::string_view name) {
    if (name.empty()) return false;
    for (const char ch : name) {
        const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_';
        if (!ok) return false;
    }
    return true;
}

std::string ruleId(std::string_view caseId, std::string_view rule) {
    return fmt::format("{}@{}", caseId, rule);
}

std::string_view toString(Better b) {
    return b == Better::Lower ? "lower" : "higher";
}

std::optional<Better> betterFromString(std::string_view s) {
    if (s == "lower") return Better::Lower;
    if (s == "higher") return Better::Higher;
    return std::nullopt;
}

std::string QualityRegression::describe() const {
    return fmt::format("{} {:.4g}, was {:.4g} ({} is better; noise band {:.4g})", metric, newValue,
                       oldValue, toString(better), band);
}

std::optional<QualityRegression> qualityRegression(const std::string& metric,
                                                   const QualityMetric& q, double oldValue,
                                                   double newValue) {
    if (std::isnan(oldValue)) return std::nullopt;
    const double worse = q.better == Better::Lower ? newValue - oldValue : oldValue - newValue;
    if (!std::isnan(newValue) && !(worse > q.band)) return std::nullopt;
    return QualityRegression{metric, q.rule, q.better, q.band, oldValue, newValue};
}

std::vector<QualityRegression> qualityRegressions(const CaseResult& old, const CaseResult& now) {
    std::vector<QualityRegression> out;
    for (const auto& [metric, q] : now.quality) {
        const auto o = old.metrics.find(metric), n = now.metrics.find(metric);
        if (o == old.metrics.end() || n == now.metrics.end()) continue;
        if (auto r = qualityRegression(metric, q, o->second, n->second)) out.push_back(*r);
    }
    return out;
}

const RuleResult* findRule(const CaseResult& c, std::string_view name) {
    for (const RuleResult& r : c.rules)
        if (r.name == name) return &r;
    return nullptr;
}

}  // namespace glassay::reports
