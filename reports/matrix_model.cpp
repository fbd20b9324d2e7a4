// The matrix's rows and how each case differs between runs. A case's verdict on a run is its
// final status (after retries, as the gate gave it): an expected failure is still a failure, an
// unexpected pass still a pass, so a baselined bug shows where it lives. A case absent from a
// run is "not run" there and a skip says nothing about the driver: neither is a failure, and a
// case that differs only in where it ran is a coverage difference, listed after the others.
#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <set>
#include <tuple>
#include <unordered_map>

#include <fmt/format.h>

#include "reports/compare.hpp"
#include "reports/matrix_model.hpp"

namespace glassay::reports {
namespace {

// What a run's verdict on a case is, for the classification.
bool failing(Status s) {
    return severity(s).value_or(0) >= 3;  // fail, expected_fail, timeout, crash
}

Difference differenceOf(DifferenceKind kind, std::vector<std::size_t> runs,
                        std::string status = "") {
    Difference d;
    d.kind = kind, d.runs = std::move(runs), d.status = std::move(status);
    return d;
}

struct Ran {
    std::size_t run;
    Status status;
};

// The runs that gave a verdict (not absent, not skipped), in column order.
std::vector<Ran> verdicts(const std::vector<std::optional<Status>>& cells) {
    std::vector<Ran> ran;
    for (std::size_t i = 0; i < cells.size(); ++i)
        if (cells[i] && severity(*cells[i])) ran.push_back({i, *cells[i]});
    return ran;
}

// Where the verdicts switch once between failing and not failing: the index in `ran` of the
// first run after the switch; nullopt where they switch more than once or never.
std::optional<std::size_t> singleSwitch(const std::vector<Ran>& ran) {
    std::optional<std::size_t> at;
    for (std::size_t i = 1; i < ran.size(); ++i) {
        if (failing(ran[i].status) == failing(ran[i - 1].status)) continue;
        if (at) return std::nullopt;
        at = i;
    }
    return at;
}

// Whether a switch is a fix or a regression: no build is on both sides of it (the same build
// failing and passing is no change of build), and either the runs either side of it are two
// builds of one driver or every driver on one side is on the other too. It is named by the two
// versions where each side has one, else by the two runs either side of it.
std::optional<Difference> changeOfBuilds(const std::vector<Ran>& ran, std::size_t at,
                                         const std::vector<Build>& builds) {
    std::set<std::string> driversBefore, driversAfter, versionsBefore, versionsAfter;
    std::set<std::pair<std::string, std::string>> before;
    for (std::size_t i = 0; i < ran.size(); ++i) {
        const Build& b = builds.at(ran[i].run);
        if (b.driver.empty()) return std::nullopt;
        if (i < at) {
            driversBefore.insert(b.driver), versionsBefore.insert(b.version);
            before.insert({b.driver, b.version});
        } else {
            driversAfter.insert(b.driver), versionsAfter.insert(b.version);
            if (before.count({b.driver, b.version})) return std::nullopt;
        }
    }
    const Build &last = builds.at(ran[at - 1].run), &next = builds.at(ran[at].run);
    if (last.driver != next.driver && driversBefore != driversAfter) return std::nullopt;
    Difference d = differenceOf(
        failing(ran.front().status) ? DifferenceKind::Fixed : DifferenceKind::Regressed,
        {ran[at - 1].run, ran[at].run});
    if (versionsBefore.size() == 1 && versionsAfter.size() == 1 &&
        !versionsBefore.begin()->empty() && !versionsAfter.begin()->empty())
        d.from = *versionsBefore.begin(), d.to = *versionsAfter.begin();
    return d;
}

// No run fails or all do, but the statuses differ (pass and warn, fail and crash). Where there
// are two statuses, the runs of the worse one (of the rarer where both are as bad).
std::optional<Difference> oddStatus(const std::vector<Ran>& ran) {
    std::map<Status, std::vector<std::size_t>> runsOf;
    for (const Ran& r : ran) runsOf[r.status].push_back(r.run);
    if (runsOf.size() != 2) return std::nullopt;
    const auto& [a, runsA] = *runsOf.begin();
    const auto& [b, runsB] = *std::next(runsOf.begin());
    const int sa = *severity(a), sb = *severity(b);
    const bool pickA = sa != sb ? sa > sb : runsA.size() < runsB.size();
    return differenceOf(DifferenceKind::OnlyOn, pickA ? runsA : runsB,
                        std::string(toString(pickA ? a : b)));
}

Difference coverageOf(const std::vector<std::optional<Status>>& cells) {
    Difference d = differenceOf(DifferenceKind::Coverage, {});
    for (std::size_t i = 0; i < cells.size(); ++i)
        if (!cells[i] || !severity(*cells[i])) d.runs.push_back(i);
    return d;
}

// "A", "A and B", "A, B and C"; beyond `most`, "5 runs".
std::string joinNames(const std::vector<std::size_t>& runs, const std::vector<std::string>& names,
                      std::size_t most) {
    if (runs.size() > most) return fmt::format("{} runs", runs.size());
    std::string out;
    for (std::size_t i = 0; i < runs.size(); ++i)
        out += (i == 0 ? "" : i + 1 == runs.size() ? " and " : ", ") + names.at(runs[i]);
    return out;
}

int urgency(DifferenceKind k) {
    return static_cast<int>(k);  // the enum is declared most urgent first
}

}  // namespace

std::optional<Difference> classifyCase(const std::vector<std::optional<Status>>& cells,
                                       const std::vector<Build>& builds) {
    if (std::adjacent_find(cells.begin(), cells.end(), std::not_equal_to<>()) == cells.end())
        return std::nullopt;  // the same everywhere, "not run" included
    const std::vector<Ran> ran = verdicts(cells);
    const bool sameVerdicts = std::all_of(
        ran.begin(), ran.end(), [&](const Ran& r) { return r.status == ran.front().status; });
    if (sameVerdicts) return coverageOf(cells);

    if (const auto at = singleSwitch(ran))
        if (auto change = changeOfBuilds(ran, *at, builds)) return change;
    std::vector<std::size_t> failingRuns, passingRuns;
    for (const Ran& r : ran) (failing(r.status) ? failingRuns : passingRuns).push_back(r.run);
    if (!failingRuns.empty() && !passingRuns.empty()) {
        // The driver that alone gets it right is the news; otherwise the ones that fail.
        if (passingRuns.size() == 1 && ran.size() >= 3)
            return differenceOf(DifferenceKind::PassesOnlyOn, passingRuns);
        return differenceOf(DifferenceKind::FailsOnlyOn, failingRuns);
    }
    if (auto odd = oddStatus(ran)) return odd;
    return differenceOf(DifferenceKind::Differs, {});
}

std::string differenceText(const Difference& d, const std::vector<std::string>& names,
                           std::size_t count) {
    const bool one = count == 1;
    const auto name = [&](std::size_t i) { return names.at(d.runs.at(i)); };
    const auto runs = [&](std::size_t most) { return joinNames(d.runs, names, most); };
    switch (d.kind) {
        case DifferenceKind::Regressed:
        case DifferenceKind::Fixed:
            return fmt::format("{} between {} and {}",
                               d.kind == DifferenceKind::Fixed ? "fixed" : "regressed",
                               d.from.empty() ? name(0) : d.from, d.to.empty() ? name(1) : d.to);
        case DifferenceKind::FailsOnlyOn:
            return fmt::format("{} only on {}", one ? "fails" : "fail", runs(4));
        case DifferenceKind::PassesOnlyOn:
            return fmt::format("{} only on {}", one ? "passes" : "pass", runs(4));
        case DifferenceKind::OnlyOn:
            return fmt::format("{} only on {}", d.status, runs(4));
        case DifferenceKind::Differs:
            return one ? "differs" : "differ";
        case DifferenceKind::Coverage:
            return fmt::format("skipped or not run on {}", runs(3));
    }
    return "differs";
}

namespace {

void addRows(Matrix& m) {
    std::unordered_map<std::string, std::size_t> rowOf;
    for (std::size_t r = 0; r < m.runs.size(); ++r) {
        for (const MatrixCase& c : m.runs[r].cases) {
            auto [it, added] = rowOf.emplace(c.id, m.rows.size());
            if (added)
                m.rows.push_back({c.id,
                                  c.feature,
                                  c.api,
                                  std::vector<const MatrixCase*>(m.runs.size(), nullptr),
                                  {}});
            // The first case of an id where a run repeats it (a bad merge).
            if (!m.rows[it->second].cells[r]) m.rows[it->second].cells[r] = &c;
        }
    }
}

void classifyRows(Matrix& m) {
    std::vector<Build> builds;
    for (const MatrixRun& run : m.runs) {
        const std::string mesa = mesaVersion(run.glVersion);
        builds.push_back({driverName(run.renderer), mesa.empty() ? run.glVersion : mesa});
    }
    for (std::size_t i = 0; i < m.rows.size(); ++i) {
        MatrixRow& row = m.rows[i];
        std::vector<std::optional<Status>> cells;
        for (const MatrixCase* c : row.cells)
            cells.push_back(c ? c->status : std::optional<Status>());
        row.difference = classifyCase(cells, builds);
        if (!row.difference) continue;
        (row.difference->kind == DifferenceKind::Coverage ? m.coverage : m.differences)
            .push_back(i);
    }
    // Most urgent first, then by the runs they name, so that "2 fail only on zink" stand
    // together; stable, so each group keeps the runs' case order.
    std::stable_sort(m.differences.begin(), m.differences.end(), [&](std::size_t a, std::size_t b) {
        const Difference &da = *m.rows[a].difference, &db = *m.rows[b].difference;
        return std::tuple(urgency(da.kind), da.runs.size(), da.runs) <
               std::tuple(urgency(db.kind), db.runs.size(), db.runs);
    });
}

std::string plural(std::size_t n, std::string_view one, std::string_view many) {
    return fmt::format("{} {}", n, n == 1 ? one : many);
}

std::string headlineOf(const Matrix& m) {
    std::vector<std::string> names;
    for (const MatrixRun& run : m.runs) names.push_back(run.name);
    if (m.runs.size() == 1) {
        const MatrixRun& run = m.runs.front();
        const auto isFailing = [](const MatrixCase& c) { return c.status && isFailure(*c.status); };
        const auto first = std::find_if(run.cases.begin(), run.cases.end(), isFailing);
        const auto failures = std::count_if(run.cases.begin(), run.cases.end(), isFailing);
        return fmt::format("One run, {}, of which {} the gate{}; add runs to compare.",
                           plural(run.cases.size(), "case", "cases"),
                           failures == 1 ? "1 fails" : fmt::format("{} fail", failures),
                           first == run.cases.end() ? "" : "; start with " + first->id);
    }
    const std::string coverage =
        m.coverage.empty() ? ""
                           : fmt::format(" {} run on some of the runs only (skipped or absent).",
                                         plural(m.coverage.size(), "case is", "cases are"));
    if (m.differences.empty())
        return "No case differs in status between the runs that ran it." + coverage;
    // The groups in reading order: "2 fail only on zink, 1 fixed between A and B".
    std::vector<std::pair<std::string, std::size_t>> groups;
    for (const std::size_t i : m.differences) {
        const Difference& d = *m.rows[i].difference;
        const std::string key = differenceText(d, names, 2);
        if (groups.empty() || groups.back().first != key) groups.emplace_back(key, 0);
        ++groups.back().second;
    }
    std::string parts;
    std::size_t shown = 0;
    for (std::size_t g = 0; g < groups.size() && g < 2; ++g) {
        const Difference& d = *m.rows[m.differences[shown]].difference;
        parts += (g == 0 ? "" : ", ") +
                 fmt::format("{} {}", groups[g].second, differenceText(d, names, groups[g].second));
        shown += groups[g].second;
    }
    if (shown < m.differences.size())
        parts += fmt::format(", {} other", m.differences.size() - shown);
    return fmt::format("{} between runs: {}; start with {}.{}",
                       plural(m.differences.size(), "case differs", "cases differ"), parts,
                       m.rows[m.differences.front()].id, coverage);
}

// Compares dotted versions by their numbers ("0.10.0" after "0.9.2"); text after a number
// ("-dev") compares as text.
bool olderVersion(const std::string& a, const std::string& b) {
    std::size_t i = 0, k = 0;
    while (i < a.size() && k < b.size()) {
        if (std::isdigit(static_cast<unsigned char>(a[i])) &&
            std::isdigit(static_cast<unsigned char>(b[k]))) {
            std::size_t ei = i, ek = k;
            while (ei < a.size() && std::isdigit(static_cast<unsigned char>(a[ei]))) ++ei;
            while (ek < b.size() && std::isdigit(static_cast<unsigned char>(b[ek]))) ++ek;
            const std::string na = a.substr(i, ei - i), nb = b.substr(k, ek - k);
            if (na.size() != nb.size()) return na.size() < nb.size();
            if (na != nb) return na < nb;
            i = ei, k = ek;
        } else {
            if (a[i] != b[k]) return a[i] < b[k];
            ++i, ++k;
        }
    }
    return a.size() - i < b.size() - k;
}

std::vector<std::string> notesOf(const std::vector<MatrixRun>& runs) {
    std::string newest;
    for (const MatrixRun& run : runs)
        if (newest.empty() || olderVersion(newest, run.glassayVersion)) newest = run.glassayVersion;
    std::vector<std::string> notes;
    for (const MatrixRun& run : runs) {
        std::vector<std::string> parts;
        if (run.glassayVersion != newest)
            parts.push_back(fmt::format(
                "glassay {}, not {} like the newest run here",
                run.glassayVersion.empty() ? "version unknown" : run.glassayVersion, newest));
        if (run.schema != kResultsSchema || !run.partial.empty())
            parts.push_back(fmt::format("schema {}, read partially", run.schema));
        std::string note;
        for (const std::string& p : parts) note += (note.empty() ? "" : "; ") + p;
        notes.push_back(note);
    }
    return notes;
}

}  // namespace

Matrix buildMatrix(std::vector<MatrixRun> runs) {
    Matrix m;
    m.runs = std::move(runs);
    addRows(m);
    classifyRows(m);
    m.headline = headlineOf(m);
    m.columnNotes = notesOf(m.runs);
    return m;
}

}  // namespace glassay::reports
