#include "harness/gate/rules_gate.hpp"

#include <fmt/format.h>

#include "harness/gate/judge.hpp"
#include "reports/gate_text.hpp"
#include "reports/writers.hpp"

namespace glassay::gate {

namespace {

using reports::CaseResult;
using reports::RuleResult;
using reports::Status;

// Marks the gate text of a rule that fails only because an earlier run was better.
constexpr std::string_view kWorseThan = "fails the gate: worse than ";

enum class Reading { Fine, Listed, Covered, UnexpectedPass, Unexpected };

// How the baseline reads one rule whose own outcome is rule.status, in a case whose own outcome
// is `own`.
Reading readRule(const GateSetup& g, const std::string& caseId, Status own, const RuleResult& rule,
                 const BaselineEntry** line) {
    *line = g.baseline ? g.baseline->find(reports::ruleId(caseId, rule.name)) : nullptr;
    if (*line) {
        if (rule.status == (*line)->expected) return Reading::Listed;
        if (passed(rule.status)) return Reading::UnexpectedPass;
        return reports::isFailure(rule.status) ? Reading::Unexpected : Reading::Fine;
    }
    if (!reports::isFailure(rule.status)) return Reading::Fine;
    const BaselineEntry* caseLine = g.baseline ? g.baseline->find(caseId) : nullptr;
    if (caseLine && caseLine->expected == own && !g.baseline->listsRulesOf(caseId)) {
        *line = caseLine;
        return Reading::Covered;
    }
    return Reading::Unexpected;
}

// The gate's reading of one rule that fails unexpectedly.
void unexpectedRule(const GateSetup& g, const CaseResult& r, const BaselineEntry* line,
                    RuleResult& rule) {
    const std::string id = reports::ruleId(r.id, rule.name);
    const std::string ended = std::string(toString(rule.status));
    if (const auto* p = g.flakes ? g.flakes->match(id) : nullptr) {
        rule.status = Status::KnownFlake;
        rule.gate = fmt::format("ended {}, but {} lists /{}/ as flaky; does not fail the gate",
                                ended, p->where.text(), p->text);
    } else if (r.status == Status::Flake || r.status == Status::KnownFlake) {
        rule.status = r.status;
        rule.gate =
            fmt::format("ended {} in a case the gate found flaky; does not fail the gate", ended);
    } else if (line) {
        rule.gate = fmt::format("fails the gate: unexpected {} ({} expects {})", ended,
                                line->where.text(), expectationName(line->expected));
    } else {
        const BaselineEntry* caseLine = g.baseline ? g.baseline->find(r.id) : nullptr;
        rule.gate = caseLine ? fmt::format(
                                   "fails the gate: unexpected {}; {} lists the case as {}, but "
                                   "not {}@{}",
                                   ended, caseLine->where.text(),
                                   expectationName(caseLine->expected), r.id, rule.name)
                             : fmt::format("fails the gate: unexpected {}", ended);
    }
}

// A case whose own reading passed the gate fails it for `why`, said first in its message.
void failCase(CaseResult& r, const std::string& why) {
    if (!reports::isFailure(r.status)) r.status = Status::Fail;
    r.gate = why + (r.gate.empty() ? "" : "; " + r.gate);
    r.message = why + (r.message.empty() ? "" : "\n" + r.message);
}

}  // namespace

Against Against::read(const std::filesystem::path& file) {
    Against a;
    a.path = file.string();
    try {
        for (CaseResult& c : reports::readResultsJson(reports::resultsFileOf(file)).cases) {
            const std::string id = c.id;
            a.cases.emplace(id, std::move(c));
        }
    } catch (const reports::ResultsError& e) {
        throw InputError(fmt::format("--against: {}", e.what()));
    }
    return a;
}

bool anyRuleUnexpected(const GateSetup& g, const CaseResult& first) {
    for (const RuleResult& rule : first.rules) {
        const BaselineEntry* line = nullptr;
        if (readRule(g, first.id, first.status, rule, &line) == Reading::Unexpected) return true;
    }
    return false;
}

// "rule X@r: <why>", and how many more fail with it.
std::string failingRulesText(const CaseResult& r, const std::vector<const RuleResult*>& failing) {
    constexpr std::string_view kPrefix = "fails the gate: ";
    std::string why = failing.front()->gate;
    if (why.starts_with(kPrefix)) why.erase(0, kPrefix.size());
    std::string text =
        fmt::format("fails the gate: rule {}@{} {}", r.id, failing.front()->name, why);
    if (failing.size() > 1) text += fmt::format(" (and {} more rules)", failing.size() - 1);
    return text;
}

void judgeRules(const GateSetup& g, Status own, CaseResult& r) {
    for (RuleResult& rule : r.rules) {
        const BaselineEntry* line = nullptr;
        const Reading reading = readRule(g, r.id, own, rule, &line);
        if (line) rule.baseline = line->text();
        const std::string ended = std::string(toString(rule.status));
        switch (reading) {
            case Reading::Fine:
                break;
            case Reading::Listed:
                rule.status = Status::ExpectedFail;
                rule.gate = fmt::format("expected: {} lists it as {} and it ended {}",
                                        line->where.text(), expectationName(line->expected), ended);
                break;
            case Reading::Covered:
                rule.status = Status::ExpectedFail;
                rule.gate = fmt::format(
                    "expected: covered by the case's line at {}, which lists none of its rules "
                    "(failures.txt lists them one by one)",
                    line->where.text());
                break;
            case Reading::UnexpectedPass:
                rule.status = Status::UnexpectedPass;
                rule.gate = fmt::format(
                    "fails the gate: {} lists it as {} but it ended {}; remove that line from the "
                    "baseline",
                    line->where.text(), expectationName(line->expected), ended);
                break;
            case Reading::Unexpected:
                unexpectedRule(g, r, line, rule);
                break;
        }
    }
    const std::vector<const RuleResult*> failing = reports::failingRules(r);
    if (!failing.empty() && !reports::isFailure(r.status))
        failCase(r, failingRulesText(r, failing));
}

namespace {

// "<failed>; worse than PATH: m1; m2 (and 3 more metrics)", naming the first `shown` metrics.
std::string worseText(const std::string& failed, const std::string& path,
                      const std::vector<std::string>& metrics, std::size_t shown) {
    std::string text = failed;
    if (metrics.empty()) return text;
    text += fmt::format("{}worse than {}: ", failed.empty() ? "" : "; ", path);
    for (std::size_t i = 0; i < metrics.size() && i < shown; ++i)
        text += (i ? "; " : "") + metrics[i];
    if (metrics.size() > shown)
        text += fmt::format(" (and {} more metrics)", metrics.size() - shown);
    return text;
}

}  // namespace

void judgeAgainst(const GateSetup& g, CaseResult& r) {
    if (!g.against) return;
    const auto old = g.against->cases.find(r.id);
    if (old == g.against->cases.end()) return;
    r.regressions = reports::qualityRegressions(old->second, r);
    std::vector<std::string> worse;  // one line per rule or case-wide metric, in order
    for (RuleResult& rule : r.rules) {
        std::vector<std::string> quality;
        for (const reports::QualityRegression& q : r.regressions)
            if (q.rule == rule.name) quality.push_back(q.describe());
        // A rule the baseline covers only through its case's line is new if the earlier run
        // passed it: that line was written before the rule failed.
        const RuleResult* before = reports::findRule(old->second, rule.name);
        const bool listed = g.baseline && g.baseline->find(reports::ruleId(r.id, rule.name));
        const bool newlyFailing =
            rule.status == Status::ExpectedFail && !listed && before &&
            (passed(before->status) || before->status == Status::UnexpectedPass);
        if (quality.empty() && !newlyFailing) continue;
        const std::string failed =
            newlyFailing ? fmt::format("failed, where {} passed it", g.against->path) : "";
        const std::string why = worseText(failed, g.against->path, quality, quality.size());
        rule.gate = rule.gate.empty() || rule.gate.starts_with("expected")
                        ? "fails the gate: " + why
                        : rule.gate + "; " + why;
        if (!reports::isFailure(rule.status)) rule.status = Status::Fail;
        // The case's message names the first metric only; the rule's row has them all.
        worse.push_back(fmt::format("{}@{} {}", r.id, rule.name,
                                    worseText(failed, g.against->path, quality, 1)));
    }
    for (const reports::QualityRegression& q : r.regressions)
        if (!reports::findRule(r, q.rule))
            worse.push_back(
                fmt::format("{} worse than {}: {}", r.id, g.against->path, q.describe()));
    if (worse.empty()) return;
    std::string text = "fails the gate: " + worse.front();
    if (worse.size() > 1)
        text += fmt::format("; and {} more {}", worse.size() - 1,
                            r.regressions.size() == worse.size() ? "metrics" : "rules or metrics");
    failCase(r, text);
}

bool ruleFailedItself(const RuleResult& rule) {
    return rule.status == Status::ExpectedFail ||
           (reports::isFailure(rule.status) && rule.status != Status::UnexpectedPass &&
            !rule.gate.starts_with(kWorseThan));
}

}  // namespace glassay::gate
