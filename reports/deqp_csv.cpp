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

std::vector<const CaseResult*> byName(const RunResults& run) {
    std::vector<const CaseResult*> cases;
    for (const CaseResult& c : run.cases) cases.push_back(&c);
    std::sort(cases.begin(), cases.end(),
              [](const CaseResult* a, const CaseResult* b) { return a->id < b->id; });
    return cases;
}

}  // namespace

std::string deqpStatusName(const CaseResult& c) {
    const auto* row = std::find_if(std::begin(kDeqpNames), std::end(kDeqpNames),
                                   [&](const auto& r) { return r.first == c.status; });
    const std::string name(row->second);
    if (c.status != Status::UnexpectedPass) return name;
    // The first attempt's outcome; a results.json without attempts passed outright.
    const bool warned = !c.attempts.empty() && c.attempts.front().status == Status::Warn;
    return name + (warned ? "(Warn)" : "(Pass)");
}

std::string deqpResultsCsv(const RunResults& run) {
    std::string out;
    for (const CaseResult* c : byName(run))
        out += fmt::format("{},{},{:.3f}\n", c->id, deqpStatusName(*c), c->duration_s);
    return out;
}

std::string deqpFailuresCsv(const RunResults& run) {
    std::string out;
    for (const CaseResult* c : byName(run))
        if (isFailure(c->status)) out += fmt::format("{},{}\n", c->id, deqpStatusName(*c));
    return out;
}

void writeDeqpCsv(const std::filesystem::path& dir, const RunResults& run) {
    writeFileAtomically(dir / "results.csv", deqpResultsCsv(run));
    writeFileAtomically(dir / "failures.csv", deqpFailuresCsv(run));
}

}  // namespace glassay::reports
