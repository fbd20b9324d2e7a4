#include "reports/rules_json.hpp"

#include <fmt/format.h>

#include "reports/escape.hpp"
#include "reports/strict_json.hpp"

namespace glassay::reports {

using nlohmann::json;
using namespace strict;

namespace {

Better betterField(const json& object, const std::string& path) {
    const std::string s = stringField(object, "better", path);
    const std::optional<Better> b = betterFromString(s);
    if (!b) fail(join(path, "better"), fmt::format("expected lower or higher, got '{}'", s));
    return *b;
}

}  // namespace

void addRuleFields(json& out, const CaseResult& c) {
    json rules = json::array();
    for (const RuleResult& r : c.rules)
        rules.push_back({{"name", toValidUtf8(r.name)},
                         {"status", toString(r.status)},
                         {"message", toValidUtf8(r.message)},
                         {"baseline", toValidUtf8(r.baseline)},
                         {"gate", toValidUtf8(r.gate)}});
    json quality = json::object();
    for (const auto& [metric, q] : c.quality)
        quality[toValidUtf8(metric)] = {
            {"rule", toValidUtf8(q.rule)}, {"better", toString(q.better)}, {"band", q.band}};
    json regressions = json::array();
    for (const QualityRegression& r : c.regressions)
        regressions.push_back({{"metric", toValidUtf8(r.metric)},
                               {"rule", toValidUtf8(r.rule)},
                               {"better", toString(r.better)},
                               {"band", r.band},
                               {"old", finiteOrNull(r.oldValue)},
                               {"new", finiteOrNull(r.newValue)}});
    out["rules"] = std::move(rules);
    out["quality"] = std::move(quality);
    out["regressions"] = std::move(regressions);
}

void readRuleFields(const json& j, const std::string& path, CaseResult& c) {
    if (j.contains("rules")) {
        const json& rules = arrayField(j, "rules", path);
        for (std::size_t i = 0; i < rules.size(); ++i) {
            const std::string p = index(join(path, "rules"), i);
            expectObject(rules[i], p);
            RuleResult r{stringField(rules[i], "name", p), statusField(rules[i], p),
                         stringField(rules[i], "message", p), stringField(rules[i], "baseline", p),
                         stringField(rules[i], "gate", p)};
            if (!validRuleName(r.name))
                fail(join(p, "name"),
                     fmt::format("'{}' is not a rule name ([a-z0-9_]+)", quoteForMessage(r.name)));
            c.rules.push_back(std::move(r));
        }
    }
    if (j.contains("quality")) {
        const std::string qp = join(path, "quality");
        for (const auto& [metric, q] : objectField(j, "quality", path).items()) {
            const std::string p = join(qp, quoteForMessage(metric));
            expectObject(q, p);
            c.quality[metric] = {stringField(q, "rule", p), betterField(q, p),
                                 numberField(q, "band", p)};
        }
    }
    if (j.contains("regressions")) {
        const json& regressions = arrayField(j, "regressions", path);
        for (std::size_t i = 0; i < regressions.size(); ++i) {
            const std::string p = index(join(path, "regressions"), i);
            expectObject(regressions[i], p);
            const json& r = regressions[i];
            c.regressions.push_back({stringField(r, "metric", p), stringField(r, "rule", p),
                                     betterField(r, p), numberField(r, "band", p),
                                     numberField(r, "old", p), numberField(r, "new", p)});
        }
    }
}

}  // namespace glassay::reports
