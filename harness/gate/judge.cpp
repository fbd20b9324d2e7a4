#include "harness/gate/judge.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace glassay::gate {

namespace {

using reports::Status;

const BaselineEntry* entryFor(const GateSetup& g, const std::string& id) {
    return g.baseline ? g.baseline->find(id) : nullptr;
}

// A failure the baseline does not account for.
bool unexpectedFailure(const GateSetup& g, const reports::CaseResult& first) {
    if (!reports::isFailure(first.status)) return false;
    const BaselineEntry* e = entryFor(g, first.id);
    return !(e && e->expected == first.status);
}

}  // namespace

bool passed(reports::Status s) {
    return s == reports::Status::Pass || s == reports::Status::Warn;
}

bool wantsRetry(const GateSetup& g, const std::vector<reports::CaseResult>& attempts,
                bool retryTimeouts) {
    const reports::CaseResult& first = attempts.front();
    if (!unexpectedFailure(g, first) && !anyRuleUnexpected(g, first)) return false;
    if (g.flakes && g.flakes->match(first.id)) return false;
    if (passed(attempts.back().status) && attempts.size() > 1) return false;
    const int retries = first.status != Status::Timeout ? g.retries
                        : retryTimeouts                 ? std::min(g.retries, 1)
                                                        : 0;
    return static_cast<int>(attempts.size()) <= retries;
}

namespace {

// The case as a whole, read against its own line.
reports::CaseResult judgeCase(const GateSetup& g,
                              const std::vector<reports::CaseResult>& attempts) {
    reports::CaseResult r = attempts.front();
    r.attempts.clear();
    for (const reports::CaseResult& a : attempts)
        r.attempts.push_back({a.status, a.message, a.duration_s});
    const Status outcome = r.status;
    const BaselineEntry* e = entryFor(g, r.id);
    if (e) r.baseline = e->text();

    if (e && outcome == e->expected) {
        r.status = Status::ExpectedFail;
        r.gate = fmt::format("expected: {} lists it as {} and it ended {}; does not fail the gate",
                             e->where.text(), expectationName(e->expected), toString(outcome));
        return r;
    }
    if (e && passed(outcome)) {
        r.status = Status::UnexpectedPass;
        r.gate = fmt::format(
            "fails the gate: {} lists it as {} but it ended {}; remove that line "
            "from the baseline",
            e->where.text(), expectationName(e->expected), toString(outcome));
        // The message is what a dashboard shows first: it must say what to do.
        r.message = r.gate + (r.message.empty() ? "" : "\n" + r.message);
        return r;
    }
    if (!reports::isFailure(outcome)) {
        r.gate = e ? fmt::format("listed at {} but ended {} here; does not fail the gate",
                                 e->where.text(), toString(outcome))
                   : "";
        return r;
    }

    const std::string expectedNote =
        e ? fmt::format(" ({} expects {})", e->where.text(), expectationName(e->expected)) : "";
    if (const auto* p = g.flakes ? g.flakes->match(r.id) : nullptr) {
        r.status = Status::KnownFlake;
        r.gate = fmt::format("ended {}{}, but {} lists /{}/ as flaky; does not fail the gate",
                             toString(outcome), expectedNote, p->where.text(), p->text);
        return r;
    }
    const auto pass = std::find_if(attempts.begin() + 1, attempts.end(),
                                   [](const reports::CaseResult& a) { return passed(a.status); });
    if (pass != attempts.end()) {
        r.status = Status::Flake;
        r.gate = fmt::format(
            "flaky: ended {}{}, then {} on attempt {} of {} in a fresh process; "
            "does not fail the gate, but fix it or list it in --flakes",
            toString(outcome), expectedNote, toString(pass->status), pass - attempts.begin() + 1,
            attempts.size());
        return r;
    }
    r.gate = attempts.size() > 1
                 ? fmt::format("fails the gate: unexpected {}{} on all {} attempts",
                               toString(outcome), expectedNote, attempts.size())
                 : fmt::format("fails the gate: unexpected {}{}", toString(outcome), expectedNote);
    return r;
}

}  // namespace

reports::CaseResult judge(const GateSetup& g, const std::vector<reports::CaseResult>& attempts) {
    reports::CaseResult r = judgeCase(g, attempts);
    judgeRules(g, attempts.front().status, r);
    judgeAgainst(g, r);
    return r;
}

reports::CaseResult skippedByList(const PatternList::Pattern& p, reports::CaseResult base) {
    base.status = Status::Skip;
    base.message = fmt::format("not run: {} lists /{}/ in the skips file", p.where.text(), p.text);
    base.gate = "skipped by the skips file; does not fail the gate";
    base.attempts.clear();
    return base;
}

namespace {

// The lines of the rules that failed in the case's own run: those the baseline expected (listed
// or covered by the case's line) to `kept`, the others to `added`.
void addRuleLines(const reports::CaseResult& c, std::string& kept, std::string& added) {
    for (const reports::RuleResult& rule : c.rules)
        if (ruleFailedItself(rule))
            (rule.status == Status::ExpectedFail ? kept : added) +=
                fmt::format("{},Fail\n", reports::ruleId(c.id, rule.name));
}

}  // namespace

std::string failuresTxt(const reports::RunResults& run) {
    std::string kept, added, removed, worse;
    for (const reports::CaseResult& c : run.cases) {
        const Status own = reports::ownOutcome(c);
        // c.baseline is "Fail (file:line)": its first word is the expectation that was matched.
        const std::string listedAs = c.baseline.substr(0, c.baseline.find(' '));
        for (const reports::QualityRegression& q : c.regressions)
            worse +=
                fmt::format("#   {}: {}\n", q.rule.empty() ? c.id : reports::ruleId(c.id, q.rule),
                            q.describe());
        if (c.status == Status::Flake || c.status == Status::KnownFlake) continue;
        if (c.status == Status::UnexpectedPass) {
            removed += fmt::format("#   {},{}  (listed {})\n", c.id, listedAs, c.baseline);
            continue;
        }
        const bool listedWarn = own == Status::Warn && listedAs == "Warn";
        if (!reports::isFailure(own) && !listedWarn) continue;
        (listedAs == expectationName(own) ? kept : added) +=
            fmt::format("{},{}\n", c.id, expectationName(own));
        addRuleLines(c, kept, added);
    }
    std::string out = fmt::format(
        "# glassay failures on {} ({}), {}.\n"
        "# The baseline that describes this run: copy it over the baseline to adopt it.\n",
        run.environment.gl_renderer, run.environment.gl_version, run.environment.started);
    if (!kept.empty()) out += "# Expected failures the baseline already lists:\n" + kept;
    if (!added.empty()) out += "# New in this run (unexpected):\n" + added;
    if (!removed.empty()) out += "# Passed although listed; their lines are gone:\n" + removed;
    if (!worse.empty())
        out += "# Worse than the earlier run (quality regressions, not baseline lines):\n" + worse;
    return out;
}

std::vector<std::string> staleEntries(const GateSetup& g, const std::vector<std::string>& allIds) {
    std::vector<std::string> stale;
    if (!g.baseline) return stale;
    for (const BaselineEntry& e : g.baseline->entries())
        // A rule's line is stale when its case is: which rules a case has is known once it ran.
        if (std::find(allIds.begin(), allIds.end(), e.id.substr(0, e.id.find('@'))) == allIds.end())
            stale.push_back(e.where.text() + " " + e.id);
    return stale;
}

}  // namespace glassay::gate
