// The page `glassay matrix` writes: the sentence to start from, the cases that differ between
// runs, each run's summary and feature x API table, then every case by run. Built like index.html
// (html::appendHead: the same Content-Security-Policy, only the nonce'd style and script run;
// every string from a run escaped), but it embeds nothing: each cell links to the case on its
// run's own index.html and to its image files, so a matrix of ten runs stays small.
#include <map>

#include <fmt/format.h>

#include "reports/escape.hpp"
#include "reports/gate_text.hpp"
#include "reports/html_parts.hpp"
#include "reports/matrix_model.hpp"
#include "reports/writers.hpp"

namespace glassay::reports {
namespace {

namespace fs = std::filesystem;
using html::orDash;

// Only what the shared style sheet lacks: the cells and the columns that stand out.
constexpr std::string_view kMatrixStyle = R"css(
.lead { font-size: 16px; font-weight: 600; margin: 0; }
table.runs td, table.runs th { vertical-align: top; overflow-wrap: anywhere; }
.note { color: var(--fail); font-weight: 600; }
th.note-col { background: var(--warn-bg); }
table.cases { width: 100%; table-layout: fixed; }
table.cases th.case, table.cases td.case { width: 22%; overflow-wrap: anywhere; }
table.cases td { vertical-align: top; overflow-wrap: anywhere; font-size: 12.5px; }
td.m { background: var(--status-bg); border-left: 3px solid var(--status, var(--border)); }
td.m .s { font-weight: 700; color: var(--status); text-transform: uppercase; font-size: 11px; }
td.m .msg { display: block; color: var(--text); }
td.m .msg.same { color: var(--muted); font-style: italic; }
td.m .img { margin-right: 6px; font-size: 11.5px; white-space: nowrap; }
td.notrun { color: var(--muted); font-style: italic; }
td.kind { font-weight: 600; }
details.feature { margin-bottom: 10px; }
details.feature > summary { font-weight: 600; margin-bottom: 6px; }
.run-summary { margin-bottom: 18px; }
)css";

constexpr std::size_t kShortMessage = 70;

std::vector<std::string> runNames(const Matrix& m) {
    std::vector<std::string> names;
    for (const MatrixRun& run : m.runs) names.push_back(run.name);
    return names;
}

// How much of a case a table shows in each cell.
enum class Detail {
    Full,     // Differences: the message and links to every image
    Compact,  // all cases: a message only where it differs from the column before; images of
              // the cases that did not pass (those worth opening)
};

void appendMessage(std::string& out, const std::string& message) {
    const std::string_view first = firstLine(message);
    const std::string shown = quoteForMessage(first, kShortMessage);
    if (shown.empty()) return;
    if (shown.size() == first.size() && first.size() == message.size())
        fmt::format_to(std::back_inserter(out), "<span class=\"msg\">{}</span>", escapeHtml(shown));
    else
        fmt::format_to(std::back_inserter(out), "<span class=\"msg\" title=\"{}\">{}</span>",
                       escapeHtml(message), escapeHtml(shown));
}

// One cell: the status (linking to the case on its run's page), the message's first line
// (shortened, the whole message in its title) and links to its artifacts, as `detail` says.
// `left` is the same case in the column before, if any.
void appendCell(std::string& out, const MatrixRun& run, const MatrixCase* c, const MatrixCase* left,
                const fs::path& outDir, Detail detail) {
    if (!c) {
        out += "<td class=\"notrun\">not run</td>";
        return;
    }
    const std::string status = escapeHtml(c->statusText);
    fmt::format_to(std::back_inserter(out), "<td class=\"m status-{}\">", status);
    const std::string link = caseLink(run, *c, outDir);
    if (link.empty())
        fmt::format_to(std::back_inserter(out), "<span class=\"s\">{}</span>", status);
    else
        fmt::format_to(std::back_inserter(out), "<a class=\"s\" href=\"{}\">{}</a>", link, status);
    const bool sameAsLeft = left && left->message == c->message && !c->message.empty();
    if (detail == Detail::Full || !sameAsLeft)
        appendMessage(out, c->message);
    else
        out += "<span class=\"msg same\">same message</span>";
    const bool images = detail == Detail::Full || c->status != Status::Pass;
    for (const auto& [name, relative] : c->artifacts) {
        const std::string href = images ? runLink(run, outDir, relative) : "";
        if (!href.empty())
            fmt::format_to(std::back_inserter(out), "<a class=\"img\" href=\"{}\">{}</a>", href,
                           escapeHtml(name));
    }
    out += "</td>";
}

// A column's head: its name and, visibly, what sets it apart (another glassay or schema).
void appendRunHeads(std::string& out, const Matrix& m) {
    for (std::size_t i = 0; i < m.runs.size(); ++i) {
        const std::string& note = m.columnNotes[i];
        fmt::format_to(
            std::back_inserter(out), "<th{}>{}{}</th>", note.empty() ? "" : " class=\"note-col\"",
            escapeHtml(m.runs[i].name),
            note.empty() ? "" : "<br><span class=\"note\">" + escapeHtml(note) + "</span>");
    }
}

// A case's row: id, then (for differences) the classification, then a cell per run.
void appendRow(std::string& out, const Matrix& m, const MatrixRow& row, const fs::path& outDir,
               std::string_view kind, Detail detail) {
    fmt::format_to(std::back_inserter(out), "<tr><td class=\"case\"><code>{}</code></td>",
                   escapeHtml(row.id));
    if (!kind.empty())
        fmt::format_to(std::back_inserter(out), "<td class=\"kind\">{}</td>", escapeHtml(kind));
    for (std::size_t r = 0; r < m.runs.size(); ++r) {
        appendCell(out, m.runs[r], row.cells[r], r > 0 ? row.cells[r - 1] : nullptr, outDir,
                   detail);
    }
    out += "</tr>\n";
}

void appendTableHead(std::string& out, const Matrix& m, bool withKind) {
    out += "<table class=\"cases\"><thead><tr><th class=\"case\">case</th>";
    if (withKind) out += "<th>how it differs</th>";
    appendRunHeads(out, m);
    out += "</tr></thead><tbody>\n";
}

void appendRunsTable(std::string& out, const Matrix& m, const fs::path& outDir) {
    out +=
        "<section class=\"panel\" id=\"runs\">\n<h2>Runs</h2>\n<table class=\"runs\"><thead><tr>"
        "<th>column</th><th>renderer</th><th>GL version</th><th>backend</th><th>glassay</th>"
        "<th>results schema</th><th>report</th></tr></thead><tbody>\n";
    for (std::size_t i = 0; i < m.runs.size(); ++i) {
        const MatrixRun& run = m.runs[i];
        const std::string report = runLink(run, outDir, "index.html");
        const std::string results = runLink(run, outDir, "results.json");
        fmt::format_to(std::back_inserter(out),
                       "<tr><th>{}{}</th><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
                       "<td>",
                       escapeHtml(run.name),
                       m.columnNotes[i].empty()
                           ? ""
                           : "<br><span class=\"note\">" + escapeHtml(m.columnNotes[i]) + "</span>",
                       orDash(run.renderer), orDash(run.glVersion), orDash(run.backend),
                       orDash(run.glassayVersion), orDash(run.schema));
        if (!report.empty())
            fmt::format_to(std::back_inserter(out), "<a href=\"{}\">index.html</a> ", report);
        if (!results.empty())
            fmt::format_to(std::back_inserter(out), "<a href=\"{}\">results.json</a>", results);
        out += "</td></tr>\n";
        if (!run.partial.empty())
            fmt::format_to(std::back_inserter(out),
                           "<tr><td></td><td colspan=\"6\" class=\"gate-note\">read partially: "
                           "{}</td></tr>\n",
                           escapeHtml(run.partial));
    }
    out += "</tbody></table>\n</section>\n";
}

// The cases that ran on some runs only, grouped by their statuses per run: mostly whole APIs a
// backend has no context for, which one line each says better than a row per case.
void appendCoverage(std::string& out, const Matrix& m) {
    if (m.coverage.empty()) return;
    std::map<std::vector<std::string>, std::vector<std::size_t>> groups;
    for (const std::size_t i : m.coverage) {
        std::vector<std::string> statuses;
        for (const MatrixCase* c : m.rows[i].cells)
            statuses.push_back(c ? c->statusText : std::string("not run"));
        groups[statuses].push_back(i);
    }
    fmt::format_to(std::back_inserter(out),
                   "<details class=\"feature\"><summary>Ran on some runs only ({}): the same "
                   "status wherever they ran</summary>\n<table class=\"cases\"><thead><tr>"
                   "<th class=\"case\">cases</th>",
                   m.coverage.size());
    appendRunHeads(out, m);
    out += "</tr></thead><tbody>\n";
    for (const auto& [statuses, rows] : groups) {
        out += "<tr><td class=\"case\">";
        for (const std::size_t i : rows)
            fmt::format_to(std::back_inserter(out), "<code>{}</code> ", escapeHtml(m.rows[i].id));
        out += "</td>";
        for (const std::string& s : statuses)
            fmt::format_to(std::back_inserter(out), "<td class=\"{}\">{}</td>",
                           s == "not run" ? "notrun" : "m status-" + escapeHtml(s), escapeHtml(s));
        out += "</tr>\n";
    }
    out += "</tbody></table>\n</details>\n";
}

void appendDifferences(std::string& out, const Matrix& m, const fs::path& outDir) {
    const std::vector<std::string> names = runNames(m);
    fmt::format_to(std::back_inserter(out),
                   "<section class=\"panel\" id=\"differences\">\n<h2>Differences ({})</h2>\n",
                   m.differences.size());
    html::appendNote(out,
                     "Cases whose status differs between the runs that ran them, most urgent "
                     "first. A case absent from a run is not run there, not a failure; an "
                     "expected failure (the baseline's) is still a failure.");
    if (!html::appendNoneIfEmpty(out, m.differences.size())) {
        appendTableHead(out, m, true);
        for (const std::size_t i : m.differences)
            appendRow(out, m, m.rows[i], outDir, differenceText(*m.rows[i].difference, names),
                      Detail::Full);
        out += "</tbody></table>\n";
    }
    appendCoverage(out, m);
    out += "</section>\n";
}

void appendSummaries(std::string& out, const Matrix& m, const fs::path& outDir) {
    out += "<section class=\"panel\" id=\"summaries\">\n<h2>Each run</h2>\n";
    for (const MatrixRun& run : m.runs) {
        const RunResults r = asRunResults(run);
        fmt::format_to(std::back_inserter(out),
                       "<div class=\"run-summary\"><h3 class=\"sub\">{}</h3>\n<div class=\"tiles\">"
                       "<div class=\"tile\"><span class=\"n\">{}</span><span class=\"label\">"
                       "cases</span></div>",
                       escapeHtml(run.name), run.cases.size());
        const std::map<Status, int> counts = r.summary();
        for (const Status s : html::shownStatuses(r))
            fmt::format_to(std::back_inserter(out),
                           "<div class=\"tile status-{0}{1}\"><span class=\"n\">{2}</span>"
                           "<span class=\"label\">{0}</span></div>",
                           toString(s), counts.at(s) == 0 ? " zero" : "", counts.at(s));
        if (r.cases.size() < run.cases.size())
            fmt::format_to(std::back_inserter(out),
                           "<div class=\"tile\"><span class=\"n\">{}</span><span class=\"label\">"
                           "status unknown here</span></div>",
                           run.cases.size() - r.cases.size());
        out += "</div>\n";
        // The table's cells link to each API's table on the run's own page.
        const std::string report = runLink(run, outDir, "index.html");
        html::appendApiTable(out, r, html::matrixApis(r), report.empty() ? "#" : report + "#", "");
        out += "</div>\n";
    }
    out += "</section>\n";
}

// Every case by run, one collapsed block per feature; open where some case differs.
void appendAllCases(std::string& out, const Matrix& m, const fs::path& outDir) {
    RunResults all;
    for (const MatrixRow& row : m.rows) {
        CaseResult c;
        c.feature = row.feature;
        all.cases.push_back(std::move(c));
    }
    fmt::format_to(std::back_inserter(out),
                   "<section class=\"panel\" id=\"cases\">\n<h2>All cases ({})</h2>\n",
                   m.rows.size());
    html::appendNoneIfEmpty(out, m.rows.size());
    for (const std::string& feature : html::matrixFeatures(all)) {
        std::size_t count = 0, differing = 0;
        for (const MatrixRow& row : m.rows) {
            if (row.feature != feature) continue;
            ++count;
            if (row.difference && row.difference->kind != DifferenceKind::Coverage) ++differing;
        }
        if (count == 0) continue;
        fmt::format_to(std::back_inserter(out),
                       "<details class=\"feature\"{}><summary>{} ({}, {} {})</summary>\n",
                       differing > 0 ? " open" : "", orDash(feature), count, differing,
                       differing == 1 ? "differs" : "differ");
        appendTableHead(out, m, false);
        for (const MatrixRow& row : m.rows)
            if (row.feature == feature) appendRow(out, m, row, outDir, "", Detail::Compact);
        out += "</tbody></table>\n</details>\n";
    }
    out += "</section>\n";
}

}  // namespace

std::string renderMatrixHtml(const Matrix& m, const fs::path& outDir, std::string_view generator) {
    const std::string nonce = html::makeNonce();
    std::string out;
    std::string names;
    for (const MatrixRun& run : m.runs)
        names += (names.empty() ? "" : " &middot; ") + escapeHtml(run.name);
    html::appendHead(out, nonce, fmt::format("glassay matrix: {} runs", m.runs.size()),
                     std::string(html::styleSheet()) + std::string(kMatrixStyle));
    fmt::format_to(std::back_inserter(out),
                   "<body>\n<header class=\"top\"><div class=\"brand\">glassay</div>"
                   "<div class=\"headline\"><h1>Matrix of {} runs</h1><p class=\"sub\">{}</p>"
                   "</div></header>\n<main>\n<section class=\"panel\" id=\"start\">"
                   "<p class=\"lead\">{}</p></section>\n",
                   m.runs.size(), names, escapeHtml(m.headline));
    appendDifferences(out, m, outDir);
    appendRunsTable(out, m, outDir);
    appendSummaries(out, m, outDir);
    appendAllCases(out, m, outDir);
    html::appendFoot(out,
                     fmt::format("glassay {} &middot; <a href=\"matrix.json\">matrix.json</a>",
                                 orDash(generator)),
                     nonce, html::matrixScript());
    return out;
}

void writeMatrix(const fs::path& outDir, const Matrix& m, std::string_view generator) {
    const std::string json = matrixToJson(m, outDir).dump(2, ' ', /*ensure_ascii=*/false,
                                                          nlohmann::json::error_handler_t::replace);
    writeFileAtomically(outDir / "matrix.json", json + "\n");
    writeFileAtomically(outDir / "index.html", renderMatrixHtml(m, outDir, generator));
}

}  // namespace glassay::reports
