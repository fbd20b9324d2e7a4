#include "reports/deqp_csv.hpp"

#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "reports/writers.hpp"

namespace glassay::reports {

namespace {

// The one table from glassay's statuses to deqp-runner's (its RunnerStatus names). Only
// UnexpectedPass needs more than the status: deqp-runner names the outcome inside it.
constexpr std::pair<Status, std::string_view> kDeqpNames[] = {
    {Status::Pass, "Pass"},
    {Status::Fail, "Fail"},
    {Status::Warn, "Warn"},
    {Status::Skip, "Skip"},
    {Status::Crash, "Crash"},
    {Status::Timeout, "Timeout"},
    {Status::ExpectedFail, "ExpectedFail"},
    {Status::UnexpectedPass, "UnexpectedImprovement"},
    {Status::KnownFlake, "KnownFlake"},
    {Status::Flake, "Flake"},
};

std::string_view deqpName(Status s) {
    const auto* row = std::find_if(std::begin(kDeqpNames), std::end(kDeqpNames),
                                   [&](const auto& r) { return r.first == s; });
    return row->second;
}

// One line of either file: a case, or a rule of one as "<case>@<rule>".
struct Row {
    std::string name, status;
    bool failing = false;
    double seconds = 0;
};

// Every case and every rule, sorted by name as deqp-runner sorts its results (plain byte
// order), so a rule's row follows its case's. A rule's time is 0: the case measures none per
// rule, and deqp-runner writes its piglit subtests with a zero duration too.
std::vector<Row> rowsByName(const RunResults& run) {
    std::vector<Row> rows;
    for (const CaseResult& c : run.cases) {
        rows.push_back({c.id, deqpStatusName(c), isFailure(c.status), c.duration_s});
        for (const RuleResult& r : c.rules)
            rows.push_back({ruleId(c.id, r.name), deqpStatusName(r), isFailure(r.status), 0});
    }
    std::stable_sort(rows.begin(), rows.end(),
                     [](const Row& a, const Row& b) { return a.name < b.name; });
    return rows;
}

}  // namespace

std::string deqpStatusName(const CaseResult& c) {
    const std::string name(deqpName(c.status));
    if (c.status != Status::UnexpectedPass) return name;
    // The first attempt's outcome; a results.json without attempts passed outright.
    const bool warned = ownOutcome(c) == Status::Warn;
    return name + (warned ? "(Warn)" : "(Pass)");
}

std::string deqpStatusName(const RuleResult& r) {
    const std::string name(deqpName(r.status));
    // A rule has no attempts of its own: what passed is all that is known.
    return r.status == Status::UnexpectedPass ? name + "(Pass)" : name;
}

std::string deqpResultsCsv(const RunResults& run) {
    std::string out;
    for (const Row& row : rowsByName(run))
        out += fmt::format("{},{},{:.3f}\n", row.name, row.status, row.seconds);
    return out;
}

std::string deqpFailuresCsv(const RunResults& run) {
    std::string out;
    for (const Row& row : rowsByName(run))
        if (row.failing) out += fmt::format("{},{}\n", row.name, row.status);
    return out;
}

void writeDeqpCsv(const std::filesystem::path& dir, const RunResults& run) {
    writeFileAtomically(dir / "results.csv", deqpResultsCsv(run));
    writeFileAtomically(dir / "failures.csv", deqpFailuresCsv(run));
}

}  // namespace glassay::reports
