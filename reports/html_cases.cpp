// The cases of index.html: one collapsible block per case with its message, tables and images.
// PNG artifacts are embedded as data: URIs so the file works when copied alone; other artifacts
// (EXR, which browsers cannot show) are relative links into the report directory.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>

#include <OpenImageIO/strutil.h>
#include <fmt/format.h>

#include "reports/escape.hpp"
#include "reports/html_parts.hpp"

namespace glassay::reports::html {
namespace {

// Bigger images are linked instead of embedded, to keep index.html loadable.
constexpr std::uintmax_t kMaxEmbeddedBytes = 16u << 20;

// Images of a case in the order a reader compares them; other names follow alphabetically.
constexpr std::array<std::string_view, 6> kImageOrder = {"actual", "expected", "reference",
                                                         "error",  "diff",     "mask"};

struct Png {
    std::string bytes;
    int width = 0, height = 0;
};

// Case-insensitive: "actual.PNG" is a PNG too. `suffix` is lower case.
bool endsWith(std::string_view s, std::string_view suffix) {
    const auto lower = [](char ch) { return ch >= 'A' && ch <= 'Z' ? char(ch - 'A' + 'a') : ch; };
    return s.size() >= suffix.size() && std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(),
                                                   [&](char a, char b) { return a == lower(b); });
}

std::uint32_t bigEndian32(std::string_view b) {
    return (std::uint32_t(std::uint8_t(b[0])) << 24) | (std::uint32_t(std::uint8_t(b[1])) << 16) |
           (std::uint32_t(std::uint8_t(b[2])) << 8) | std::uint32_t(std::uint8_t(b[3]));
}

// Reads a PNG file and its size from the IHDR chunk. Checking the signature means that only real
// PNG data is ever embedded under the image/png type.
std::optional<Png> loadPng(const std::filesystem::path& file) {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    if (ec || size > kMaxEmbeddedBytes || size < 24) return std::nullopt;
    std::ifstream in(file, std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    Png png{buffer.str()};
    const std::string_view b = png.bytes;
    if (!in || b.size() < 24 || b.substr(0, 8) != "\x89PNG\r\n\x1a\n" || b.substr(12, 4) != "IHDR")
        return std::nullopt;
    const std::uint32_t width = bigEndian32(b.substr(16, 4)), height = bigEndian32(b.substr(20, 4));
    if (width == 0 || height == 0 || width > 65535 || height > 65535) return std::nullopt;
    png.width = static_cast<int>(width);
    png.height = static_cast<int>(height);
    return png;
}

int imageRank(std::string_view name) {
    const auto it = std::find(kImageOrder.begin(), kImageOrder.end(), name);
    return static_cast<int>(it - kImageOrder.begin());
}

void appendStatusBadge(std::string& out, Status s) {
    fmt::format_to(std::back_inserter(out), "<span class=\"badge status-{0}\">{0}</span>",
                   toString(s));
}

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
                   "&middot; reference {} &middot; analysis {}</p>\n",
                   formatSeconds(t.setup_s), formatSeconds(t.render_s), formatSeconds(t.readback_s),
                   formatSeconds(t.reference_s), formatSeconds(t.analysis_s));
}

// Small renders are hard to see at 1x: start at the largest zoom that keeps them within 256 px.
int initialZoom(int largestSide) {
    for (const int zoom : {8, 4, 2})
        if (largestSide * zoom <= 256) return zoom;
    return 1;
}

// A PNG artifact to show: loaded, or shown as a placeholder naming the file.
struct Figure {
    std::string name, relative;
    std::optional<Png> png;
};

void appendFigure(std::string& out, const Figure& f, int zoom) {
    if (!f.png) {
        fmt::format_to(std::back_inserter(out),
                       "<figure><div class=\"placeholder\">not embedded: missing, unreadable or "
                       "too large</div><figcaption>{}: <a href=\"{}\">{}</a></figcaption>"
                       "</figure>\n",
                       escapeHtml(f.name), encodeUrlPath(f.relative), escapeHtml(f.relative));
        return;
    }
    // width/height start at the initial zoom so the page reads well even without script.
    fmt::format_to(std::back_inserter(out),
                   "<figure><img class=\"artifact\" alt=\"{0}\" title=\"{0}: click to zoom\" "
                   "width=\"{1}\" height=\"{2}\" data-w=\"{3}\" data-h=\"{4}\" "
                   "src=\"data:image/png;base64,{5}\"><figcaption>{0} &middot; {3}&times;{4}"
                   "</figcaption></figure>\n",
                   escapeHtml(f.name), f.png->width * zoom, f.png->height * zoom, f.png->width,
                   f.png->height, OIIO::Strutil::base64_encode(f.png->bytes));
}

void appendArtifacts(std::string& out, const CaseResult& c, const std::filesystem::path& dir) {
    std::vector<std::pair<std::string, std::string>> artifacts(c.artifacts.begin(),
                                                               c.artifacts.end());
    std::stable_sort(artifacts.begin(), artifacts.end(), [](const auto& a, const auto& b) {
        return imageRank(a.first) < imageRank(b.first);
    });

    std::vector<Figure> figures;
    std::string files;
    int largestSide = 1;
    for (const auto& [name, relative] : artifacts) {
        if (endsWith(relative, ".png")) {
            figures.push_back({name, relative, loadPng(dir / relative)});
            if (const auto& png = figures.back().png)
                largestSide = std::max({largestSide, png->width, png->height});
            continue;
        }
        const char* kind = endsWith(relative, ".exr") ? " (EXR: open in an image viewer)" : "";
        fmt::format_to(std::back_inserter(files), "<li>{}: <a href=\"{}\">{}</a>{}</li>",
                       escapeHtml(name), encodeUrlPath(relative), escapeHtml(relative), kind);
    }

    if (!figures.empty()) {
        const int zoom = initialZoom(largestSide);
        fmt::format_to(std::back_inserter(out),
                       "<div class=\"images\" data-zoom=\"{}\"><div class=\"zoom\">Zoom", zoom);
        for (const int level : {1, 2, 4, 8})
            fmt::format_to(std::back_inserter(out),
                           " <button type=\"button\" data-zoom=\"{0}\">{0}&times;</button>", level);
        out += "</div><div class=\"figures\">\n";
        for (const Figure& f : figures) appendFigure(out, f, zoom);
        out += "</div></div>\n";
    }
    if (!files.empty())
        fmt::format_to(std::back_inserter(out), "<ul class=\"files\">{}</ul>\n", files);
}

void appendCase(std::string& out, const CaseResult& c, std::size_t index,
                const std::filesystem::path& dir) {
    // Passing and skipped cases start collapsed so that the problems stand out.
    const bool open = isFailure(c.status) || c.status == Status::Warn;
    fmt::format_to(std::back_inserter(out),
                   "<details class=\"case status-{0}\" id=\"{1}\" data-status=\"{0}\"{2}>\n"
                   "<summary>",
                   toString(c.status), caseAnchor(index), open ? " open" : "");
    appendStatusBadge(out, c.status);
    fmt::format_to(std::back_inserter(out),
                   "<h3 class=\"case-id\">{}</h3><span class=\"feature\">{}</span>"
                   "<span class=\"duration\">{}</span></summary>\n<div class=\"case-body\">\n",
                   escapeHtml(c.id), escapeHtml(c.feature), formatSeconds(c.duration_s));
    if (!c.description.empty())
        fmt::format_to(std::back_inserter(out), "<p class=\"description\">{}</p>\n",
                       escapeHtml(c.description));
    if (!c.message.empty())
        fmt::format_to(std::back_inserter(out), "<pre class=\"message\">{}</pre>\n",
                       escapeHtml(c.message));
    if (!c.metrics.empty() || !c.info.empty()) {
        out += "<div class=\"tables\">\n";
        appendTable(out, "Metrics", c.metrics, formatNumber);
        appendTable(out, "Info", c.info, [](const std::string& v) { return v; });
        out += "</div>\n";
    }
    appendArtifacts(out, c, dir);
    appendTiming(out, c.timing);
    out += "</div>\n</details>\n";
}

void appendToolbar(std::string& out, const std::vector<const CaseResult*>& ordered) {
    // Hidden until the script has wired it up: without script the controls would do nothing.
    out +=
        "<div class=\"toolbar\" id=\"toolbar\" hidden>\n"
        "<input type=\"search\" id=\"filter-text\" placeholder=\"Filter by text\" "
        "aria-label=\"Filter cases by text\">\n<span>";
    for (const Status s : kAllStatuses) {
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
        return isFailure(c->status) ? 0 : c->status == Status::Warn ? 1 : 2;
    };
    std::stable_sort(ordered.begin(), ordered.end(),
                     [&](const CaseResult* a, const CaseResult* b) { return group(a) < group(b); });
    return ordered;
}

std::string caseAnchor(std::size_t indexInReportOrder) {
    return fmt::format("case-{}", indexInReportOrder);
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

void appendCases(std::string& out, const std::vector<const CaseResult*>& ordered,
                 const std::filesystem::path& dir) {
    out += "<section class=\"panel\" id=\"cases\">\n<h2>Cases</h2>\n";
    appendToolbar(out, ordered);
    if (ordered.empty()) out += "<p class=\"empty\">No cases were run.</p>\n";
    for (std::size_t i = 0; i < ordered.size(); ++i) appendCase(out, *ordered[i], i, dir);
    out += "</section>\n";
}

}  // namespace glassay::reports::html
