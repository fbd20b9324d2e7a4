#include "reports/gate_text.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace glassay::reports {

bool isGateStatus(Status s) {
    return s == Status::ExpectedFail || s == Status::UnexpectedPass || s == Status::KnownFlake ||
           s == Status::Flake;
}

bool isFlaky(Status s) {
    return s == Status::KnownFlake || s == Status::Flake;
}

std::string gateSentence(const CaseResult& c) {
    if (!c.gate.empty()) return c.gate;
    switch (c.status) {
        case Status::UnexpectedPass:
            return "fails the gate: passed although the baseline lists it; remove that line from "
                   "the baseline";
        case Status::ExpectedFail:
            return "expected: the baseline lists it as it ended; does not fail the gate";
        case Status::KnownFlake:
            return "failed, but the flakes list names it; does not fail the gate";
        case Status::Flake:
            return "flaky: failed, then passed on a retry; does not fail the gate, but fix it or "
                   "list it in --flakes";
        case Status::Skip:
            return "not run; does not fail the gate";
        default:
            return isFailure(c.status)
                       ? "fails the gate: unexpected " + std::string(toString(c.status))
                       : "does not fail the gate";
    }
}

bool attemptsIdentical(const std::vector<Attempt>& attempts) {
    return attempts.size() > 1 &&
           std::all_of(attempts.begin(), attempts.end(), [&](const Attempt& a) {
               return a.status == attempts[0].status && a.message == attempts[0].message;
           });
}

std::string identicalAttemptsLine(const CaseResult& c) {
    const auto [shortest, longest] = std::minmax_element(
        c.attempts.begin(), c.attempts.end(),
        [](const Attempt& a, const Attempt& b) { return a.duration_s < b.duration_s; });
    const auto seconds = [](double s) { return fmt::format("{:.2f} s", s); };
    std::string line = fmt::format(
        "{} attempts, identical: {}, {}", c.attempts.size(), toString(c.attempts[0].status),
        shortest->duration_s == longest->duration_s
            ? seconds(shortest->duration_s) + " each"
            : seconds(shortest->duration_s) + " to " + seconds(longest->duration_s));
    const std::string_view message = firstLine(c.attempts[0].message);
    if (!message.empty() && message != firstLine(c.message)) line += fmt::format(": {}", message);
    return line;
}

namespace {

// The first line of a message, cut to a length a headline can carry.
std::string excerpt(std::string_view message) {
    constexpr std::size_t kMax = 140;
    std::string line(firstLine(message));
    if (line.size() > kMax) {
        line.resize(kMax);
        // Cut at a character boundary: never inside a UTF-8 sequence.
        while (!line.empty() && (static_cast<unsigned char>(line.back()) & 0xC0) == 0x80)
            line.pop_back();
        if (!line.empty() && static_cast<unsigned char>(line.back()) >= 0xC0) line.pop_back();
        line += "...";
    }
    return line.empty() ? "" : " (" + line + ")";
}

std::string excerpt(const CaseResult& c) {
    return excerpt(c.message);
}

std::string plural(std::size_t n, std::string_view one, std::string_view many) {
    return fmt::format("{} {}", n, n == 1 ? one : many);
}

// Report order within a group is the results' order (html::casesInReportOrder is stable).
std::vector<const CaseResult*> casesWhere(const RunResults& r, bool (*keep)(Status)) {
    std::vector<const CaseResult*> found;
    for (const CaseResult& c : r.cases)
        if (keep(c.status)) found.push_back(&c);
    return found;
}

bool isCrashOrTimeout(Status s) {
    return s == Status::Crash || s == Status::Timeout;
}

// The cases that fail the gate other than by crashing or timing out, in the results' order.
std::vector<const CaseResult*> otherFailures(const RunResults& r) {
    std::vector<const CaseResult*> found;
    for (const CaseResult& c : r.cases)
        if (failsGate(c) && !isCrashOrTimeout(c.status)) found.push_back(&c);
    return found;
}

// What follows the start case's id: its first quality regression (the metric that got worse
// says more than the message of the rule it failed), else its first failing rule, else its
// own message.
std::string startDetail(const CaseResult& c) {
    if (!c.regressions.empty()) {
        const QualityRegression& q = c.regressions.front();
        return fmt::format("{}, {}.", q.rule.empty() ? "" : "@" + q.rule, q.describe());
    }
    const auto rules = failingRules(c);
    if (!rules.empty())
        return fmt::format("@{}{}.", rules.front()->name,
                           rules.front()->message.empty()
                               ? ", " + std::string(toString(rules.front()->status))
                               : excerpt(rules.front()->message));
    if (c.status == Status::UnexpectedPass)
        return ", which passed although the baseline lists it: remove its line.";
    return excerpt(c) + ".";
}

bool isWarn(Status s) {
    return s == Status::Warn;
}
bool isSkip(Status s) {
    return s == Status::Skip;
}

}  // namespace

FirstLook firstLook(const RunResults& r) {
    if (r.cases.empty()) return {"No cases were run.", "", "", Status::Skip};
    const auto crashed = casesWhere(r, isCrashOrTimeout);
    const auto failed = otherFailures(r);
    const std::string inside = insideCounts(r);
    if (!crashed.empty()) {
        std::string also = failed.empty()
                               ? ""
                               : "and " + plural(failed.size(), "other unexpected failure",
                                                 "other unexpected failures");
        if (!inside.empty()) also += (also.empty() ? "with " : ", with ") + inside;
        return {fmt::format("{} crashed or timed out{}: start with ",
                            plural(crashed.size(), "case", "cases"),
                            also.empty() ? "" : " (" + also + ")"),
                crashed[0]->id,
                fmt::format(", {}{}.", toString(crashed[0]->status), excerpt(*crashed[0])),
                crashed[0]->status};
    }
    if (!failed.empty()) {
        const CaseResult& c = *failed[0];
        return {fmt::format("{}{}: start with ",
                            plural(failed.size(), "unexpected failure", "unexpected failures"),
                            inside.empty() ? "" : ", with " + inside),
                c.id, startDetail(c), isFailure(c.status) ? c.status : Status::Fail};
    }
    const auto flaky = casesWhere(r, isFlaky);
    if (!flaky.empty())
        return {fmt::format("The gate passes, but {}: start with ",
                            plural(flaky.size(), "case is flaky", "cases are flaky")),
                flaky[0]->id, excerpt(*flaky[0]) + ".", flaky[0]->status};
    const auto warned = casesWhere(r, isWarn), skipped = casesWhere(r, isSkip);
    if (skipped.size() == r.cases.size())
        return {fmt::format("Nothing ran: {} skipped, e.g. ",
                            plural(skipped.size(), "case was", "cases were")),
                skipped[0]->id, excerpt(*skipped[0]) + ".", Status::Skip};
    const std::string skips = skipped.empty() ? "" : fmt::format(" ({} skipped)", skipped.size());
    if (!warned.empty())
        return {fmt::format("Everything passes or matches its baseline{}; {}: start with ", skips,
                            plural(warned.size(), "warning", "warnings")),
                warned[0]->id, excerpt(*warned[0]) + ".", Status::Warn};
    return {fmt::format("Everything passes or matches its baseline{}: nothing to look at first.",
                        skips),
            "", "", Status::Pass};
}

std::vector<const RuleResult*> failingRules(const CaseResult& c) {
    std::vector<const RuleResult*> out;
    for (const RuleResult& rule : c.rules)
        if (isFailure(rule.status)) out.push_back(&rule);
    return out;
}

std::string regressionRow(std::string_view caseId, const QualityRegression& q) {
    return q.rule.empty() ? std::string(caseId) : ruleId(caseId, q.rule);
}

std::string insideCounts(const RunResults& r) {
    std::size_t rules = 0, regressions = 0;
    for (const CaseResult& c : r.cases) {
        rules += failingRules(c).size();
        regressions += c.regressions.size();
    }
    std::vector<std::string> parts;
    if (rules > 0) parts.push_back(plural(rules, "failing rule", "failing rules"));
    if (regressions > 0)
        parts.push_back(plural(regressions, "quality regression", "quality regressions"));
    return parts.size() == 2 ? parts[0] + " and " + parts[1] : parts.empty() ? "" : parts[0];
}

bool failsGate(const CaseResult& c) {
    return isFailure(c.status) || !c.regressions.empty() || !failingRules(c).empty();
}

std::string_view firstLine(std::string_view s) {
    s = s.substr(0, s.find('\n'));
    if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
    return s;
}

}  // namespace glassay::reports
