// The cases of index.html: one collapsible block per case with its message, the gate's verdict,
// tables and images. PNG artifacts are embedded as data: URIs so the file works when copied
// alone; other artifacts (EXR, which browsers cannot show) are relative links into the report
// directory.
#include <algorithm>
#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "reports/escape.hpp"
#include "reports/gate_text.hpp"
#include "reports/html_parts.hpp"

namespace glassay::reports::html {
namespace {

template <typename Map, typename Format>
void appendTable(std::string& out, std::string_view caption, const Map& rows, Format format) {
    if (rows.empty()) return;
    fmt::format_to(std::back_inserter(out), "<table class=\"kv\"><caption>{}</caption>", caption);
    for (const auto& [name, value] : rows)
        fmt::format_to(std::back_inserter(out), "<tr><td>{}</td><td>{}</td></tr>", escapeHtml(name),
                       escapeHtml(format(value)));
    out += "</table>\n";
}

// One line: the phases are context for a reader, not something to compare in a table.
void appendTiming(std::string& out, const Timing& t) {
    fmt::format_to(std::back_inserter(out),
                   "<p class=\"timing\">Timing: setup {} &middot; render {} &middot; readback {} "
                   "&middot; reference {} &middot; analysis {} &middot; images {}</p>\n",
                   formatSeconds(t.setup_s), formatSeconds(t.render_s), formatSeconds(t.readback_s),
                   formatSeconds(t.reference_s), formatSeconds(t.analysis_s),
                   formatSeconds(t.artifacts_s));
}

void appendArtifacts(std::string& out, const CaseResult& c, const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const auto& [name, relative] : c.artifacts) names.push_back(name);
    sortImageNames(names);

    std::vector<Figure> figures;
    std::string files;
    for (const std::string& name : names) {
        const std::string& relative = c.artifacts.at(name);
        if (endsWith(relative, ".png")) {
            const auto caption = c.captions.find(name);
            figures.push_back({name, relative, loadPng(dir / relative), true,
                               caption == c.captions.end() ? "" : caption->second});
            continue;
        }
        const char* kind = endsWith(relative, ".exr") ? " (EXR: open in an image viewer)" : "";
        fmt::format_to(std::back_inserter(files), "<li>{}: <a href=\"{}\">{}</a>{}</li>",
                       escapeHtml(name), encodeUrlPath(relative), escapeHtml(relative), kind);
    }
    appendFigures(out, figures);
    if (!files.empty())
        fmt::format_to(std::back_inserter(out), "<ul class=\"files\">{}</ul>\n", files);
}

// Quality regressions against an earlier run (`run --against`) come before everything else in
// the block: the case may still read warn, as it did before, while its quality got worse.
void appendRegressions(std::string& out, const CaseResult& c) {
    if (c.regressions.empty()) return;
    fmt::format_to(std::back_inserter(out),
                   "<div class=\"regressions status-fail\"><strong>Quality regression{} against "
                   "the earlier run</strong><ul class=\"plain\">",
                   c.regressions.size() == 1 ? "" : "s");
    for (const QualityRegression& q : c.regressions)
        fmt::format_to(std::back_inserter(out), "<li><code>{}</code>: {}</li>",
                       escapeHtml(regressionRow(c.id, q)), escapeHtml(q.describe()));
    out += "</ul></div>\n";
}

// One row per rule, named as results.csv and the baselines name it; the gate column only when
// the gate said something about a rule.
void appendRules(std::string& out, const CaseResult& c) {
    if (c.rules.empty()) return;
    const bool gated = std::any_of(c.rules.begin(), c.rules.end(),
                                   [](const RuleResult& r) { return !r.gate.empty(); });
    fmt::format_to(std::back_inserter(out),
                   "<table class=\"rules\"><caption>Rules ({})</caption><thead><tr><th>rule</th>"
                   "<th>status</th><th>message</th>{}</tr></thead><tbody>",
                   c.rules.size(), gated ? "<th>gate</th>" : "");
    for (const RuleResult& r : c.rules) {
        fmt::format_to(std::back_inserter(out),
                       "<tr class=\"status-{}\"><td><code>{}</code></td><td>", toString(r.status),
                       escapeHtml(ruleId(c.id, r.name)));
        appendStatusBadge(out, r.status);
        fmt::format_to(std::back_inserter(out), "</td><td>{}</td>",
                       escapeHtml(firstLine(r.message)));
        if (gated) fmt::format_to(std::back_inserter(out), "<td>{}</td>", escapeHtml(r.gate));
        out += "</tr>";
    }
    out += "</tbody></table>\n";
}

void appendCase(std::string& out, const CaseResult& c, std::size_t index,
                const std::filesystem::path& dir) {
    // Passing, skipped and expected cases start collapsed so that the problems stand out;
    // flakes stay open because they are the ones most easily forgotten.
    const bool open = failsGate(c) || isFlaky(c.status) || c.status == Status::Warn;
    fmt::format_to(std::back_inserter(out),
                   "<details class=\"case status-{0}\" id=\"{1}\" data-status=\"{0}\"{2}>\n"
                   "<summary>",
                   toString(c.status), caseAnchor(index), open ? " open" : "");
    appendStatusBadge(out, c.status);
    fmt::format_to(std::back_inserter(out),
                   "<h3 class=\"case-id\">{}</h3><span class=\"feature\">{}</span>"
                   "<span class=\"duration\">{}</span></summary>\n<div class=\"case-body\">\n",
                   escapeHtml(c.id), escapeHtml(c.feature), formatSeconds(c.duration_s));
    appendRegressions(out, c);
    if (!c.description.empty())
        fmt::format_to(std::back_inserter(out), "<p class=\"description\">{}</p>\n",
                       escapeHtml(c.description));
    if (!c.message.empty())
        fmt::format_to(std::back_inserter(out), "<pre class=\"message\">{}</pre>\n",
                       escapeHtml(c.message));
    appendRules(out, c);
    appendGateDetails(out, c);
    if (!c.metrics.empty() || !c.info.empty()) {
        out += "<div class=\"tables\">\n";
        appendTable(out, "Metrics", c.metrics, formatNumber);
        appendTable(out, "Info", c.info, [](const std::string& v) { return v; });
        out += "</div>\n";
    }
    appendCaseFigures(out, c);
    appendArtifacts(out, c, dir);
    appendTiming(out, c.timing);
    out += "</div>\n</details>\n";
}

void appendToolbar(std::string& out, const std::vector<const CaseResult*>& ordered,
                   const std::vector<Status>& statuses) {
    // Hidden until the script has wired it up: without script the controls would do nothing.
    out +=
        "<div class=\"toolbar\" id=\"toolbar\" hidden>\n"
        "<input type=\"search\" id=\"filter-text\" placeholder=\"Filter by text\" "
        "aria-label=\"Filter cases by text\">\n<span>";
    for (const Status s : statuses) {
        const auto count = std::count_if(ordered.begin(), ordered.end(),
                                         [s](const CaseResult* c) { return c->status == s; });
        fmt::format_to(std::back_inserter(out),
                       "<label class=\"chip\"><input type=\"checkbox\" data-status=\"{0}\" checked>"
                       "<span class=\"badge status-{0}\">{0} {1}</span></label> ",
                       toString(s), count);
    }
    out +=
        "</span>\n<label>Zoom <select id=\"global-zoom\"><option value=\"0\">auto</option>"
        "<option value=\"1\">1&times;</option>"
        "<option value=\"2\">2&times;</option><option value=\"4\">4&times;</option>"
        "<option value=\"8\">8&times;</option></select></label>\n"
        "<button type=\"button\" id=\"expand-all\">Expand all</button>"
        "<button type=\"button\" id=\"collapse-all\">Collapse all</button>\n"
        "<span class=\"shown\" id=\"shown\"></span>\n</div>\n";
}

}  // namespace

std::vector<const CaseResult*> casesInReportOrder(const RunResults& r) {
    std::vector<const CaseResult*> ordered;
    for (const CaseResult& c : r.cases) ordered.push_back(&c);
    const auto group = [](const CaseResult* c) {
        if (failsGate(*c)) return 0;
        if (isFlaky(c->status)) return 1;
        if (c->status == Status::ExpectedFail) return 2;
        return c->status == Status::Warn ? 3 : 4;
    };
    std::stable_sort(ordered.begin(), ordered.end(),
                     [&](const CaseResult* a, const CaseResult* b) { return group(a) < group(b); });
    return ordered;
}

std::string caseAnchor(std::size_t indexInReportOrder) {
    return fmt::format("case-{}", indexInReportOrder);
}

std::vector<Status> shownStatuses(const RunResults& r) {
    const bool gated = std::any_of(r.cases.begin(), r.cases.end(),
                                   [](const CaseResult& c) { return isGateStatus(c.status); });
    std::vector<Status> shown;
    for (const Status s : kAllStatuses)
        if (gated || !isGateStatus(s)) shown.push_back(s);
    return shown;
}

std::string formatSeconds(double s) {
    if (!std::isfinite(s)) return "-";
    if (s < 1) return fmt::format("{:.1f} ms", s * 1000);
    if (s < 60) return fmt::format("{:.2f} s", s);
    const auto whole = static_cast<long long>(s);
    return fmt::format("{} min {:02} s", whole / 60, whole % 60);
}

std::string formatNumber(double v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return fmt::format("{:.6g}", v);
}

void appendStatusBadge(std::string& out, Status s) {
    fmt::format_to(std::back_inserter(out), "<span class=\"badge status-{0}\">{0}</span>",
                   toString(s));
}

void appendCases(std::string& out, const std::vector<const CaseResult*>& ordered,
                 const std::filesystem::path& dir, const std::vector<Status>& statuses) {
    out += "<section class=\"panel\" id=\"cases\">\n<h2>Cases</h2>\n";
    appendToolbar(out, ordered, statuses);
    if (ordered.empty()) out += "<p class=\"empty\">No cases were run.</p>\n";
    for (std::size_t i = 0; i < ordered.size(); ++i) appendCase(out, *ordered[i], i, dir);
    out += "</section>\n";
}

}  // namespace glassay::reports::html
