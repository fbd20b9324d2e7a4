#include "harness/gate/judge.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace glassay::gate {

namespace {

using reports::Status;

bool passed(Status s) {
    return s == Status::Pass || s == Status::Warn;
}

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

bool wantsRetry(const GateSetup& g, const std::vector<reports::CaseResult>& attempts,
                bool retryTimeouts) {
    const reports::CaseResult& first = attempts.front();
    if (!unexpectedFailure(g, first)) return false;
    if (g.flakes && g.flakes->match(first.id)) return false;
    if (passed(attempts.back().status) && attempts.size() > 1) return false;
    const int retries = first.status != Status::Timeout ? g.retries
                        : retryTimeouts                 ? std::min(g.retries, 1)
                                                        : 0;
    return static_cast<int>(attempts.size()) <= retries;
}

reports::CaseResult judge(const GateSetup& g, const std::vector<reports::CaseResult>& attempts) {
    reports::CaseResult r = attempts.front();
    r.attempts.clear();
    for (const reports::CaseResult& a : attempts)
        r.attempts.push_back({a.status, a.message, a.duration_s});
    const Status outcome = r.status;
    const BaselineEntry* e = entryFor(g, r.id);
    if (e) r.baseline = fmt::format("{} ({})", expectationName(e->expected), e->where.text());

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

reports::CaseResult skippedByList(const PatternList::Pattern& p, reports::CaseResult base) {
    base.status = Status::Skip;
    base.message = fmt::format("not run: {} lists /{}/ in the skips file", p.where.text(), p.text);
    base.gate = "skipped by the skips file; does not fail the gate";
    base.attempts.clear();
    return base;
}

std::string failuresTxt(const reports::RunResults& run) {
    // c.baseline is "Fail (file:line)": its first word is the expectation that was matched.
    auto listedAs = [](const reports::CaseResult& c) {
        return c.baseline.substr(0, c.baseline.find(' '));
    };
    std::string kept, added, removed;
    for (const reports::CaseResult& c : run.cases) {
        if (c.status == Status::ExpectedFail) {
            kept += fmt::format("{},{}\n", c.id, listedAs(c));
        } else if (c.status == Status::UnexpectedPass) {
            removed += fmt::format("#   {},{}  (listed {})\n", c.id, listedAs(c), c.baseline);
        } else if (reports::isFailure(c.status)) {
            added += fmt::format("{},{}\n", c.id, expectationName(c.status));
        }
    }
    std::string out = fmt::format(
        "# glassay failures on {} ({}), {}.\n"
        "# The baseline that describes this run: copy it over the baseline to adopt it.\n",
        run.environment.gl_renderer, run.environment.gl_version, run.environment.started);
    if (!kept.empty()) out += "# Expected failures the baseline already lists:\n" + kept;
    if (!added.empty()) out += "# New in this run (unexpected):\n" + added;
    if (!removed.empty()) out += "# Passed although listed; their lines are gone:\n" + removed;
    return out;
}

std::vector<std::string> staleEntries(const GateSetup& g, const std::vector<std::string>& allIds) {
    std::vector<std::string> stale;
    if (!g.baseline) return stale;
    for (const BaselineEntry& e : g.baseline->entries())
        if (std::find(allIds.begin(), allIds.end(), e.id) == allIds.end())
            stale.push_back(e.where.text() + " " + e.id);
    return stale;
}

}  // namespace glassay::gate
