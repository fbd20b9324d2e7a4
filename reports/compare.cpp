// Two runs side by side: which cases and rules got worse, better, appeared, vanished or stopped
// being run, which quality metrics got worse beyond their band, what changed in the environment,
// and which metrics moved.
#include "reports/compare.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <set>
#include <type_traits>
#include <unordered_map>

#include "reports/gate_text.hpp"

namespace glassay::reports {
namespace {

using nlohmann::json;

// The first case of each id: a repeated id (a bad merge) must not make a case count twice.
std::unordered_map<std::string, const CaseResult*> indexById(const RunResults& r) {
    std::unordered_map<std::string, const CaseResult*> byId;
    for (const CaseResult& c : r.cases) byId.emplace(c.id, &c);
    return byId;
}

CaseChange makeChange(const CaseResult* oldCase, const CaseResult* newCase) {
    CaseChange change;
    change.id = newCase ? newCase->id : oldCase->id;
    if (oldCase) {
        change.oldStatus = oldCase->status;
        change.oldMessage = firstLine(oldCase->message);
        change.oldArtifacts = oldCase->artifacts;
    }
    if (newCase) {
        change.newStatus = newCase->status;
        change.newMessage = firstLine(newCase->message);
        change.newArtifacts = newCase->artifacts;
    }
    return change;
}

// Sorts a change seen in both runs (of a case or a rule) into its list; returns false when its
// status did not change.
bool classify(Comparison& out, CaseChange change) {
    if (change.oldStatus == change.newStatus) return false;
    const std::optional<int> before = severity(*change.oldStatus),
                             after = severity(*change.newStatus);
    std::vector<CaseChange>& list = !before || !after  ? out.coverage
                                    : *after > *before ? out.regressions
                                    : *after < *before ? out.fixes
                                                       : out.reclassified;
    list.push_back(std::move(change));
    return true;
}

// One rule of a case as one side of a comparison: its own result; or, where the case lacks it
// but passed, a pass (a passing case passed every check it made); nothing otherwise.
void setRuleSide(const CaseResult& c, const std::string& name, std::optional<Status>& status,
                 std::string& message) {
    if (const RuleResult* r = findRule(c, name)) {
        status = r->status;
        message = firstLine(r->message);
    } else if (severity(c.status) == 0) {
        status = Status::Pass;
    }
}

// The rules of a case in both runs: the new run's in its order, then those only the old run
// has. Returns whether any of them changed. The first rule row of a case whose own status did
// not change carries its images, so that a worse rule of a still-failing case shows them once.
bool compareRules(Comparison& out, const CaseResult& oldCase, const CaseResult& newCase) {
    if (oldCase.status == Status::Skip || newCase.status == Status::Skip) return false;
    std::vector<std::string> names;
    for (const RuleResult& r : newCase.rules) names.push_back(r.name);
    for (const RuleResult& r : oldCase.rules)
        if (!findRule(newCase, r.name)) names.push_back(r.name);
    bool changed = false, imagesShown = oldCase.status != newCase.status;
    for (const std::string& name : names) {
        CaseChange change;
        change.id = ruleId(newCase.id, name);
        setRuleSide(oldCase, name, change.oldStatus, change.oldMessage);
        setRuleSide(newCase, name, change.newStatus, change.newMessage);
        const auto rank = [](const std::optional<Status>& s) {
            return s ? severity(*s) : std::nullopt;
        };
        const std::optional<int> before = rank(change.oldStatus), after = rank(change.newStatus);
        if (!imagesShown && before && after && *before != *after) {
            change.oldArtifacts = oldCase.artifacts;
            change.newArtifacts = newCase.artifacts;
            imagesShown = true;
        }
        if (!change.oldStatus) {
            out.added.push_back(std::move(change));
            changed = true;
        } else if (!change.newStatus) {
            out.removed.push_back(std::move(change));
            changed = true;
        } else {
            changed = classify(out, std::move(change)) || changed;
        }
    }
    return changed;
}

// The metrics in `quality` are left out: a quality regression is not repeated as a drift.
void compareMetrics(Comparison& out, const CaseResult& oldCase, const CaseResult& newCase,
                    const std::vector<QualityRegression>& quality) {
    for (const auto& [metric, oldValue] : oldCase.metrics) {
        // A metric only one run has is a change in the case, not a measurement that moved.
        const auto it = newCase.metrics.find(metric);
        if (it == newCase.metrics.end() || isTimeMetric(metric)) continue;
        if (std::any_of(quality.begin(), quality.end(),
                        [&](const QualityRegression& q) { return q.metric == metric; }))
            continue;
        if (auto drift = metricDrift(newCase.id, metric, oldValue, it->second, out.threshold))
            out.drifts.push_back(std::move(*drift));
    }
}

std::string limitText(const json& limits, const std::string& name) {
    if (!limits.is_object() || !limits.contains(name)) return "absent";
    return limits.at(name).dump(-1, ' ', false, json::error_handler_t::replace);
}

// One change "<key>.<name>" per name whose value differs between the objects or is absent from one.
void appendEntryChanges(std::vector<FieldChange>& out, std::string_view key, const json& a,
                        const json& b) {
    std::set<std::string> names;
    for (const json* object : {&a, &b})
        if (object->is_object())
            for (const auto& item : object->items()) names.insert(item.key());
    for (const std::string& name : names) {
        const bool same = a.is_object() && b.is_object() && a.contains(name) && b.contains(name) &&
                          a.at(name) == b.at(name);
        if (!same)
            out.push_back({std::string(key) + "." + name, limitText(a, name), limitText(b, name)});
    }
}

void appendListChanges(EnvironmentDiff& diff, const std::vector<std::string>& a,
                       const std::vector<std::string>& b) {
    const std::set<std::string> before(a.begin(), a.end());
    const std::set<std::string> after(b.begin(), b.end());
    std::set_difference(after.begin(), after.end(), before.begin(), before.end(),
                        std::back_inserter(diff.extensionsAdded));
    std::set_difference(before.begin(), before.end(), after.begin(), after.end(),
                        std::back_inserter(diff.extensionsRemoved));
}

// The contexts of the APIs other than the primary one (whose fields are the environment's own):
// "apis.gles1.gl_version" and the like where they differ, and their extensions as
// "gles1: GL_OES_..." among the added and removed ones.
void appendApiChanges(EnvironmentDiff& diff, std::vector<FieldChange>& entries, const json& a,
                      const json& b, const std::string& primary) {
    const auto before = contextsByApi(a), after = contextsByApi(b);
    std::set<std::string> apis;
    for (const auto* m : {&before, &after})
        for (const auto& [api, e] : *m) apis.insert(api);
    auto text = [](const std::map<std::string, json>& m, const std::string& api, const char* key) {
        const auto it = m.find(api);
        if (it == m.end() || !it->second.contains(key)) return std::string("absent");
        const json& v = it->second.at(key);
        return v.is_string() ? v.get<std::string>() : v.dump();
    };
    auto extensions = [](const std::map<std::string, json>& m, const std::string& api) {
        std::vector<std::string> out;
        const auto it = m.find(api);
        if (it != m.end() && it->second.contains("extensions") &&
            it->second["extensions"].is_array())
            for (const json& e : it->second["extensions"])
                if (e.is_string()) out.push_back(e.get<std::string>());
        return out;
    };
    for (const std::string& api : apis) {
        if (api == primary) continue;
        for (const char* key : {"available", "reason", "gl_vendor", "gl_renderer", "gl_version"}) {
            const std::string x = text(before, api, key), y = text(after, api, key);
            if (x != y) entries.push_back({"apis." + api + "." + key, x, y});
        }
        EnvironmentDiff lists;
        appendListChanges(lists, extensions(before, api), extensions(after, api));
        for (const std::string& e : lists.extensionsAdded)
            diff.extensionsAdded.push_back(api + ": " + e);
        for (const std::string& e : lists.extensionsRemoved)
            diff.extensionsRemoved.push_back(api + ": " + e);
    }
}

// The comparable fields: text fields first, then the entries of object fields (the limits);
// the list (the extensions) as added and removed names.
EnvironmentDiff compareEnvironments(const Environment& a, const Environment& b) {
    EnvironmentDiff diff;
    std::vector<FieldChange> entries;
    forEachField(a, b, [&](const EnvironmentField& f, const auto& before, const auto& after) {
        using Value = std::decay_t<decltype(before)>;
        if (!f.comparable) return;
        if constexpr (std::is_same_v<Value, std::string>) {
            if (before != after) diff.fields.push_back({std::string(f.key), before, after});
        } else if constexpr (std::is_same_v<Value, json>) {
            if (f.key == "apis")
                appendApiChanges(diff, entries, before, after, b.api);
            else
                appendEntryChanges(entries, f.key, before, after);
        } else if constexpr (std::is_same_v<Value, std::vector<std::string>>) {
            appendListChanges(diff, before, after);
        }
    });
    diff.fields.insert(diff.fields.end(), entries.begin(), entries.end());
    std::sort(diff.extensionsAdded.begin(), diff.extensionsAdded.end());
    std::sort(diff.extensionsRemoved.begin(), diff.extensionsRemoved.end());
    return diff;
}

}  // namespace

std::optional<int> severity(Status s) {
    switch (s) {
        case Status::Pass:
        case Status::UnexpectedPass:
            return 0;
        case Status::Warn:
        case Status::Flake:
        case Status::KnownFlake:
            return 1;
        case Status::Fail:
        case Status::ExpectedFail:
            return 3;
        case Status::Timeout:
            return 4;
        case Status::Crash:
            return 5;
        case Status::Skip:
            return std::nullopt;
    }
    return std::nullopt;
}

std::optional<MetricDrift> metricDrift(const std::string& id, const std::string& metric,
                                       double oldValue, double newValue, double threshold) {
    MetricDrift d{id, metric, oldValue, newValue};
    // Equal values (the same infinity included) and NaN on both sides did not move.
    if (oldValue == newValue || (std::isnan(oldValue) && std::isnan(newValue))) return std::nullopt;
    if (!std::isfinite(oldValue) || !std::isfinite(newValue)) {
        d.change = std::nan("");
        return d;
    }
    // A ratio to zero is meaningless: a metric that was exactly 0 drifts by its absolute change.
    d.absolute = oldValue == 0;
    d.change = d.absolute ? newValue - oldValue : (newValue - oldValue) / std::fabs(oldValue);
    // A hair of tolerance: 1.0 -> 1.05 is 5 % to a reader, though 5.0000000000000044 % in binary.
    if (!(std::fabs(d.change) > threshold * (1 + 1e-9))) return std::nullopt;
    return d;
}

Comparison compareRuns(const RunResults& oldRun, const RunResults& newRun, double threshold) {
    Comparison out;
    out.threshold = threshold;
    out.oldEnvironment = oldRun.environment;
    out.newEnvironment = newRun.environment;
    const auto oldById = indexById(oldRun), newById = indexById(newRun);
    out.oldCases = oldById.size();
    out.newCases = newById.size();

    std::set<std::string> seen;
    for (const CaseResult& newCase : newRun.cases) {
        if (!seen.insert(newCase.id).second) continue;
        const auto old = oldById.find(newCase.id);
        if (old == oldById.end()) {
            out.added.push_back(makeChange(nullptr, &newCase));
            continue;
        }
        const CaseResult& oldCase = *old->second;
        bool changed = classify(out, makeChange(&oldCase, &newCase));
        changed = compareRules(out, oldCase, newCase) || changed;
        const std::vector<QualityRegression> quality = qualityRegressionsBetween(oldCase, newCase);
        for (const QualityRegression& q : quality)
            out.quality.push_back({regressionRow(newCase.id, q), q});
        if (!changed && quality.empty()) ++out.unchanged;
        compareMetrics(out, oldCase, newCase, quality);
    }
    seen.clear();
    for (const CaseResult& oldCase : oldRun.cases)
        if (seen.insert(oldCase.id).second && !newById.count(oldCase.id))
            out.removed.push_back(makeChange(&oldCase, nullptr));

    out.environment = compareEnvironments(oldRun.environment, newRun.environment);
    return out;
}

bool hasRegressions(const Comparison& c) {
    return !c.regressions.empty() || !c.quality.empty();
}

std::vector<QualityRegression> qualityRegressionsBetween(const CaseResult& old,
                                                         const CaseResult& now) {
    CaseResult declared;
    declared.metrics = now.metrics;
    declared.quality = now.quality;
    // emplace keeps the new run's declaration where both runs have one.
    for (const auto& [metric, q] : old.quality) declared.quality.emplace(metric, q);
    return qualityRegressions(old, declared);
}

}  // namespace glassay::reports
