// The page `glassay compare --out DIR` writes: what changed between two runs, with the images of
// each regression and fix before and after, side by side. Built like index.html: self-contained
// (images as data: URIs from both run directories), everything escaped, and the same
// Content-Security-Policy (html::appendHead).
#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>

#include <fmt/format.h>

#include "reports/compare.hpp"
#include "reports/escape.hpp"
#include "reports/html_parts.hpp"
#include "reports/writers.hpp"

namespace glassay::reports {
namespace {

// Only what the shared style sheet lacks: the two sides of a change.
constexpr std::string_view kCompareStyle = R"css(
.sides { display: grid; grid-template-columns: 1fr 1fr; gap: 12px; margin-bottom: 8px; }
.side h4 { margin: 0 0 4px; font-size: 12px; color: var(--muted); text-transform: uppercase; }
.side .message { margin: 0; }
.pair { margin-bottom: 10px; }
.pair > .figures { gap: 10px; }
.arrow { color: var(--muted); }
table.list { width: 100%; }
table.list td { overflow-wrap: anywhere; vertical-align: top; }
.change { font-weight: 600; }  /* not coloured: whether up is worse depends on the metric */
)css";

using html::orDash;

std::string statusBadge(const std::optional<Status>& s) {
    if (!s) return "<span class=\"badge\">absent</span>";
    std::string out;
    html::appendStatusBadge(out, *s);
    return out;
}

struct Runs {
    const std::filesystem::path& oldDir;
    const std::filesystem::path& newDir;
};

// The PNG artifacts of either side, in the order a reader compares them.
std::vector<std::string> pngNames(const CaseChange& c) {
    std::set<std::string> names;
    for (const auto* artifacts : {&c.oldArtifacts, &c.newArtifacts})
        for (const auto& [name, relative] : *artifacts)
            if (html::endsWith(relative, ".png")) names.insert(name);
    std::vector<std::string> ordered(names.begin(), names.end());
    html::sortImageNames(ordered);
    return ordered;
}

std::optional<html::Figure> figureOf(const std::map<std::string, std::string>& artifacts,
                                     const std::string& name, std::string_view side,
                                     const std::filesystem::path& dir) {
    const auto it = artifacts.find(name);
    if (it == artifacts.end() || !html::endsWith(it->second, ".png")) return std::nullopt;
    // The artifact path is relative to its run, not to this page: shown, never linked.
    return html::Figure{fmt::format("{} ({})", name, side), it->second,
                        html::loadPng(dir / it->second), false, ""};
}

// One row per image name, before on the left and after on the right; one zoom for all rows.
void appendImagePairs(std::string& out, const CaseChange& c, const Runs& runs) {
    std::vector<std::vector<html::Figure>> rows;
    int largestSide = 1;
    for (const std::string& name : pngNames(c)) {
        std::vector<html::Figure> row;
        if (auto f = figureOf(c.oldArtifacts, name, "before", runs.oldDir)) row.push_back(*f);
        if (auto f = figureOf(c.newArtifacts, name, "after", runs.newDir)) row.push_back(*f);
        for (const html::Figure& f : row)
            if (f.png) largestSide = std::max({largestSide, f.png->width, f.png->height});
        rows.push_back(std::move(row));
    }
    if (rows.empty()) return;
    const int zoom = html::initialZoom(largestSide);
    fmt::format_to(std::back_inserter(out),
                   "<div class=\"images\" data-zoom=\"{}\"><div class=\"zoom\">Zoom", zoom);
    for (const int level : {1, 2, 4, 8})
        fmt::format_to(std::back_inserter(out),
                       " <button type=\"button\" data-zoom=\"{0}\">{0}&times;</button>", level);
    out += "</div>\n";
    for (const auto& row : rows) {
        out += "<div class=\"pair\"><div class=\"figures\">\n";
        for (const html::Figure& f : row) html::appendFigure(out, f, zoom);
        out += "</div></div>\n";
    }
    out += "</div>\n";
}

void appendSide(std::string& out, std::string_view title, const std::string& message) {
    fmt::format_to(std::back_inserter(out),
                   "<div class=\"side\"><h4>{}</h4><pre class=\"message\">{}</pre></div>", title,
                   message.empty() ? "(no message)" : escapeHtml(message));
}

void appendChange(std::string& out, const CaseChange& c, bool open, const Runs& runs) {
    const std::optional<Status>& shown = c.newStatus ? c.newStatus : c.oldStatus;
    fmt::format_to(std::back_inserter(out), "<details class=\"case status-{}\"{}><summary>",
                   shown ? toString(*shown) : "skip", open ? " open" : "");
    fmt::format_to(std::back_inserter(out),
                   "{} <span class=\"arrow\">&rarr;</span> {}<h3 class=\"case-id\">{}</h3>"
                   "</summary>\n<div class=\"case-body\">\n<div class=\"sides\">",
                   statusBadge(c.oldStatus), statusBadge(c.newStatus), escapeHtml(c.id));
    appendSide(out, "before", c.oldMessage);
    appendSide(out, "after", c.newMessage);
    out += "</div>\n";
    appendImagePairs(out, c, runs);
    out += "</div>\n</details>\n";
}

// Regressions and fixes: one block each, with their images.
void appendChanges(std::string& out, std::string_view id, std::string_view title,
                   const std::vector<CaseChange>& changes, bool open, const Runs& runs) {
    fmt::format_to(std::back_inserter(out),
                   "<section class=\"panel\" id=\"{}\">\n<h2>{} ({})</h2>\n", id, title,
                   changes.size());
    html::appendNoneIfEmpty(out, changes.size());
    for (const CaseChange& c : changes) appendChange(out, c, open, runs);
    out += "</section>\n";
}

// Coverage changes, reclassified, new and removed cases: a table row each, no images.
void appendList(std::string& out, std::string_view id, std::string_view title,
                std::string_view note, const std::vector<CaseChange>& changes) {
    fmt::format_to(std::back_inserter(out),
                   "<section class=\"panel\" id=\"{}\">\n<h2>{} ({})</h2>\n", id, title,
                   changes.size());
    html::appendNote(out, note);
    if (html::appendNoneIfEmpty(out, changes.size())) {
        out += "</section>\n";
        return;
    }
    out +=
        "<table class=\"list\"><thead><tr><th>case</th><th>before</th><th>after</th>"
        "<th>message</th></tr></thead><tbody>\n";
    for (const CaseChange& c : changes) {
        const std::string& message = c.newMessage.empty() ? c.oldMessage : c.newMessage;
        fmt::format_to(std::back_inserter(out),
                       "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                       escapeHtml(c.id), statusBadge(c.oldStatus), statusBadge(c.newStatus),
                       escapeHtml(message));
    }
    out += "</tbody></table>\n</section>\n";
}

void appendEnvironment(std::string& out, const EnvironmentDiff& d) {
    fmt::format_to(std::back_inserter(out),
                   "<section class=\"panel\" id=\"environment\">\n<h2>Environment differences "
                   "({})</h2>\n",
                   d.size());
    html::appendNoneIfEmpty(out, d.size());
    if (!d.fields.empty()) {
        out +=
            "<table class=\"list\"><thead><tr><th>field</th><th>before</th><th>after</th></tr>"
            "</thead><tbody>\n";
        for (const FieldChange& f : d.fields)
            fmt::format_to(std::back_inserter(out),
                           "<tr><td><code>{}</code></td><td>{}</td><td>{}</td></tr>\n",
                           escapeHtml(f.field), orDash(f.oldValue), orDash(f.newValue));
        out += "</tbody></table>\n";
    }
    const auto extensions = [&](std::string_view title, const std::vector<std::string>& list) {
        if (list.empty()) return;
        fmt::format_to(std::back_inserter(out),
                       "<h3 class=\"sub\">{} ({})</h3>\n<ul class=\"extensions\">", title,
                       list.size());
        for (const std::string& e : list)
            fmt::format_to(std::back_inserter(out), "<li><code>{}</code></li>", escapeHtml(e));
        out += "</ul>\n";
    };
    extensions("Extensions added", d.extensionsAdded);
    extensions("Extensions removed", d.extensionsRemoved);
    out += "</section>\n";
}

// Metrics that got worse beyond their band: a table row each, the row named as results.csv names
// it, with the direction and band that made it a regression.
void appendQuality(std::string& out, const std::vector<QualityChange>& quality) {
    fmt::format_to(std::back_inserter(out),
                   "<section class=\"panel\" id=\"quality\">\n<h2>Quality regressions ({})</h2>\n",
                   quality.size());
    html::appendNote(out,
                     "Quality metrics worse than in the old run by more than their noise band, "
                     "whatever the status of their case: each one makes compare exit 1.");
    if (html::appendNoneIfEmpty(out, quality.size())) {
        out += "</section>\n";
        return;
    }
    out +=
        "<table class=\"list\"><thead><tr><th>rule</th><th>metric</th><th>before</th>"
        "<th>after</th><th>better</th><th>noise band</th></tr></thead><tbody>\n";
    for (const QualityChange& q : quality) {
        const QualityRegression& r = q.regression;
        fmt::format_to(std::back_inserter(out),
                       "<tr class=\"status-fail\"><td><code>{}</code></td><td>{}</td><td>{}</td>"
                       "<td class=\"change\">{}</td><td>{}</td><td>{}</td></tr>\n",
                       escapeHtml(q.id), escapeHtml(r.metric), html::formatNumber(r.oldValue),
                       html::formatNumber(r.newValue), toString(r.better),
                       html::formatNumber(r.band));
    }
    out += "</tbody></table>\n</section>\n";
}

std::string changeText(const MetricDrift& d) {
    if (std::isnan(d.change)) return "not comparable";
    if (d.absolute) return fmt::format("{:+.6g} (absolute: was 0)", d.change);
    return fmt::format("{:+.1f} %", d.change * 100);
}

void appendDrifts(std::string& out, const Comparison& c) {
    fmt::format_to(std::back_inserter(out),
                   "<section class=\"panel\" id=\"drifts\">\n<h2>Metric drifts ({})</h2>\n",
                   c.drifts.size());
    html::appendNote(
        out, fmt::format("Metrics of cases in both runs that moved by more than {} % "
                         "(by more than {} where the old value was 0).",
                         html::formatNumber(c.threshold * 100), html::formatNumber(c.threshold)));
    if (html::appendNoneIfEmpty(out, c.drifts.size())) {
        out += "</section>\n";
        return;
    }
    out +=
        "<table class=\"list\"><thead><tr><th>case</th><th>metric</th><th>before</th>"
        "<th>after</th><th>change</th></tr></thead><tbody>\n";
    for (const MetricDrift& d : c.drifts)
        fmt::format_to(std::back_inserter(out),
                       "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td>"
                       "<td class=\"change\">{}</td></tr>\n",
                       escapeHtml(d.id), escapeHtml(d.metric), html::formatNumber(d.oldValue),
                       html::formatNumber(d.newValue), changeText(d));
    out += "</tbody></table>\n</section>\n";
}

void appendTile(std::string& out, std::size_t n, std::string_view label, std::string_view cls) {
    fmt::format_to(std::back_inserter(out),
                   "<div class=\"tile {}{}\"><span class=\"n\">{}</span><span class=\"label\">{}"
                   "</span></div>",
                   cls, n == 0 ? " zero" : "", n, label);
}

void appendRunFacts(std::string& out, std::string_view side, const Environment& e) {
    fmt::format_to(std::back_inserter(out),
                   "<dt>{}</dt><dd>{} &middot; {} &middot; {} &middot; "
                   "started {} on {}</dd>",
                   side, orDash(e.gl_renderer), orDash(e.gl_version), orDash(e.backend),
                   orDash(e.started), orDash(e.host));
}

void appendSummary(std::string& out, const Comparison& c) {
    out += "<section class=\"panel\" id=\"summary\">\n<h2>Summary</h2>\n<div class=\"tiles\">";
    appendTile(out, c.regressions.size(), "regressions", "status-fail");
    appendTile(out, c.quality.size(), "quality regressions", "status-fail");
    appendTile(out, c.fixes.size(), "fixes", "status-pass");
    appendTile(out, c.coverage.size(), "coverage", "status-skip");
    appendTile(out, c.reclassified.size(), "reclassified", "status-expected_fail");
    appendTile(out, c.added.size(), "new", "");
    appendTile(out, c.removed.size(), "removed", "");
    appendTile(out, c.environment.size(), "environment", "");
    appendTile(out, c.drifts.size(), "metric drifts", "status-warn");
    appendTile(out, c.unchanged, "unchanged", "");
    out += "</div>\n<dl class=\"facts\">";
    appendRunFacts(out, "Before", c.oldEnvironment);
    appendRunFacts(out, "After", c.newEnvironment);
    fmt::format_to(std::back_inserter(out), "<dt>Cases</dt><dd>{} before, {} after</dd></dl>\n",
                   c.oldCases, c.newCases);
    out += "</section>\n";
}

// "2 regressions, 1 quality regression": the parts that are not zero.
std::string verdictText(const Comparison& c) {
    std::string text;
    const auto part = [&](std::size_t n, std::string_view what) {
        if (n == 0) return;
        fmt::format_to(std::back_inserter(text), "{}{} {}{}", text.empty() ? "" : ", ", n, what,
                       n == 1 ? "" : "s");
    };
    part(c.regressions.size(), "regression");
    part(c.quality.size(), "quality regression");
    return text.empty() ? "no regressions" : text;
}

}  // namespace

std::string renderCompareHtml(const Comparison& c, const std::filesystem::path& oldDir,
                              const std::filesystem::path& newDir) {
    const Runs runs{oldDir, newDir};
    const std::string nonce = html::makeNonce();
    std::string out;
    html::appendHead(
        out, nonce,
        fmt::format("glassay compare: {} &rarr; {}", orDash(c.oldEnvironment.gl_renderer),
                    orDash(c.newEnvironment.gl_renderer)),
        std::string(html::styleSheet()) + std::string(kCompareStyle));
    out += "<body>\n";
    const bool regressed = hasRegressions(c);
    fmt::format_to(std::back_inserter(out),
                   "<header class=\"top\"><div class=\"brand\">glassay</div>"
                   "<div class=\"headline\"><h1>Comparison</h1><p class=\"sub\">{} ({}) &rarr; "
                   "{} ({})</p></div><div class=\"verdict status-{}\">{}</div></header>\n<main>\n",
                   orDash(c.oldEnvironment.gl_renderer), orDash(c.oldEnvironment.started),
                   orDash(c.newEnvironment.gl_renderer), orDash(c.newEnvironment.started),
                   regressed ? "fail" : "pass", verdictText(c));
    appendSummary(out, c);
    appendChanges(out, "regressions", "Regressions", c.regressions, true, runs);
    appendQuality(out, c.quality);
    appendChanges(out, "fixes", "Fixes", c.fixes, false, runs);
    appendList(out, "coverage", "Coverage changes",
               "Cases that became skip or stopped being skipped: neither a regression nor a fix.",
               c.coverage);
    appendList(out, "reclassified", "Reclassified",
               "Same outcome, another reading by the gate (a baseline or flakes line changed).",
               c.reclassified);
    appendList(out, "new", "New cases", "Only in the new run.", c.added);
    appendList(out, "removed", "Removed cases", "Only in the old run.", c.removed);
    appendEnvironment(out, c.environment);
    appendDrifts(out, c);
    html::appendFoot(
        out, fmt::format("glassay {} &middot; compare", orDash(c.newEnvironment.glassay_version)),
        nonce, html::compareScript());
    return out;
}

void writeCompareHtml(const std::filesystem::path& outDir, const Comparison& c,
                      const std::filesystem::path& oldDir, const std::filesystem::path& newDir) {
    writeFileAtomically(outDir / "index.html", renderCompareHtml(c, oldDir, newDir));
}

}  // namespace glassay::reports
