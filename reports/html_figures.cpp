// A case's figures in index.html: line plots drawn as inline SVG (no script, no external
// library, so the file stays self-contained under its Content-Security-Policy), the points of
// each plot as a collapsible table for exact values, the case's own tables, and the run's table of
// implementation choices (info keys starting "choice.").
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include <fmt/format.h>

#include "reports/escape.hpp"
#include "reports/html_parts.hpp"

namespace glassay::reports::html {
namespace {

// Colours that stay apart for the common kinds of colour blindness (Okabe and Ito).
constexpr const char* kPalette[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                    "#e69f00", "#56b4e9", "#000000", "#f0e442"};

struct Range {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v) {
        if (!std::isfinite(v)) return;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    bool empty() const { return lo > hi; }
};

// Round step of 1, 2 or 5 times a power of ten, giving about `count` ticks over the range.
double niceStep(double span, int count) {
    const double raw = span / count;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (const double m : {1.0, 2.0, 5.0})
        if (raw <= m * power) return m * power;
    return 10 * power;
}

// Widens a range to whole ticks; a flat range gets a unit of room so it still has an axis.
Range padded(Range r) {
    if (r.empty()) return {0, 1};
    if (r.hi - r.lo < 1e-12 * std::max(1.0, std::abs(r.hi))) {
        const double room = std::max(std::abs(r.hi) * 0.1, 0.5);
        return {r.lo - room, r.hi + room};
    }
    const double step = niceStep(r.hi - r.lo, 5);
    return {std::floor(r.lo / step) * step, std::ceil(r.hi / step) * step};
}

void appendSvg(std::string& out, const Plot& p) {
    constexpr double width = 520, height = 280, left = 62, right = 14, top = 10, bottom = 46;
    Range xr, yr;
    for (const Series& s : p.series)
        for (const auto& [x, y] : s.points) {
            if (!std::isfinite(x) || !std::isfinite(y)) continue;
            xr.add(x);
            yr.add(y);
        }
    xr = padded(xr);
    yr = padded(yr);
    const auto px = [&](double x) {
        return left + (x - xr.lo) / (xr.hi - xr.lo) * (width - left - right);
    };
    const auto py = [&](double y) {
        return height - bottom - (y - yr.lo) / (yr.hi - yr.lo) * (height - top - bottom);
    };

    auto it = std::back_inserter(out);
    // The title goes in the figure's caption, where a long one wraps instead of being clipped.
    fmt::format_to(it,
                   "<svg class=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {} {}\" "
                   "width=\"{}\" height=\"{}\" role=\"img\" aria-label=\"{}\">\n",
                   width, height, width, height, escapeHtml(p.title));
    const double xs = niceStep(xr.hi - xr.lo, 5), ys = niceStep(yr.hi - yr.lo, 5);
    for (double x = xr.lo; x <= xr.hi + xs * 1e-9; x += xs)
        fmt::format_to(it,
                       "<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" class=\"grid\"/>"
                       "<text x=\"{0:.1f}\" y=\"{3}\" text-anchor=\"middle\">{4}</text>\n",
                       px(x), top, height - bottom, height - bottom + 14, formatNumber(x));
    for (double y = yr.lo; y <= yr.hi + ys * 1e-9; y += ys)
        fmt::format_to(it,
                       "<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" class=\"grid\"/>"
                       "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n",
                       left, py(y), width - right, left - 4, py(y) + 4, formatNumber(y));
    fmt::format_to(it,
                   "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" class=\"frame\"/>\n"
                   "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n"
                   "<text x=\"14\" y=\"{}\" text-anchor=\"middle\" transform=\"rotate(-90 14 {})\">"
                   "{}</text>\n",
                   left, top, width - left - right, height - top - bottom,
                   (left + width - right) / 2, height - 8, escapeHtml(p.x_label),
                   (top + height - bottom) / 2, (top + height - bottom) / 2, escapeHtml(p.y_label));
    for (std::size_t i = 0; i < p.series.size(); ++i) {
        const char* colour = kPalette[i % std::size(kPalette)];
        std::string points;
        for (const auto& [x, y] : p.series[i].points)
            if (std::isfinite(x) && std::isfinite(y))
                fmt::format_to(std::back_inserter(points), "{:.1f},{:.1f} ", px(x), py(y));
        fmt::format_to(
            it, "<polyline points=\"{0}\" fill=\"none\" stroke=\"{1}\" stroke-width=\"2\"/>\n",
            points, colour);
        for (const auto& [x, y] : p.series[i].points)
            if (std::isfinite(x) && std::isfinite(y))
                fmt::format_to(it, "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"2.5\" fill=\"{}\"/>",
                               px(x), py(y), colour);
        out += '\n';
    }
    out += "</svg>\n";
}

void appendLegend(std::string& out, const Plot& p) {
    out += "<ul class=\"legend\">";
    for (std::size_t i = 0; i < p.series.size(); ++i)
        fmt::format_to(
            std::back_inserter(out),
            "<li><svg width=\"14\" height=\"10\" aria-hidden=\"true\"><rect width=\"14\" "
            "height=\"10\" fill=\"{}\"/></svg> {}</li>",
            kPalette[i % std::size(kPalette)], escapeHtml(p.series[i].name));
    out += "</ul>\n";
}

// The exact values behind a plot, one column per series, one row per distinct x.
Table pointsTable(const Plot& p) {
    std::vector<double> xs;
    for (const Series& s : p.series)
        for (const auto& point : s.points) xs.push_back(point.first);
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    Table t{p.title, {p.x_label}, {}};
    for (const Series& s : p.series) t.columns.push_back(s.name);
    for (const double x : xs) {
        std::vector<std::string> row{formatNumber(x)};
        for (const Series& s : p.series) {
            const auto at = std::find_if(s.points.begin(), s.points.end(),
                                         [x](const auto& point) { return point.first == x; });
            row.push_back(at == s.points.end() ? "" : formatNumber(at->second));
        }
        t.rows.push_back(std::move(row));
    }
    return t;
}

void appendGrid(std::string& out, const Table& t, bool caption) {
    out += "<table class=\"grid-table\">";
    if (caption)
        fmt::format_to(std::back_inserter(out), "<caption>{}</caption>", escapeHtml(t.title));
    out += "<thead><tr>";
    for (const std::string& c : t.columns)
        fmt::format_to(std::back_inserter(out), "<th scope=\"col\">{}</th>", escapeHtml(c));
    out += "</tr></thead><tbody>";
    for (const auto& row : t.rows) {
        out += "<tr>";
        for (const std::string& cell : row)
            fmt::format_to(std::back_inserter(out), "<td>{}</td>", escapeHtml(cell));
        out += "</tr>";
    }
    out += "</tbody></table>\n";
}

}  // namespace

void appendCaseFigures(std::string& out, const CaseResult& c) {
    if (c.plots.empty() && c.tables.empty()) return;
    out += "<div class=\"figures\">\n";
    for (const Table& t : c.tables) appendGrid(out, t, true);
    for (const Plot& p : c.plots) {
        fmt::format_to(std::back_inserter(out),
                       "<figure class=\"plot-figure\">\n<figcaption>{}</figcaption>\n",
                       escapeHtml(p.title));
        appendSvg(out, p);
        appendLegend(out, p);
        out += "<details class=\"plot-data\"><summary>Values</summary>\n";
        appendGrid(out, pointsTable(p), false);
        out += "</details>\n</figure>\n";
    }
    out += "</div>\n";
}

void appendChoices(std::string& out, const RunResults& r) {
    Table t{"Implementation choices", {"Case", "Choice", "What this driver does"}, {}};
    for (const CaseResult& c : r.cases)
        for (const auto& [key, value] : c.info)
            if (key.starts_with("choice.")) t.rows.push_back({c.id, key.substr(7), value});
    if (t.rows.empty()) return;
    out +=
        "<section class=\"panel\" id=\"choices\">\n<h2>Implementation choices</h2>\n"
        "<p>Where the specification leaves a choice to the implementation, every allowed answer "
        "passes; this is what the driver chose.</p>\n";
    appendGrid(out, t, false);
    out += "</section>\n";
}

}  // namespace glassay::reports::html
