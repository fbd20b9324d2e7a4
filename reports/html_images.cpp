// Images embedded in the HTML pages as data: URIs, so that a page works when copied alone.
#include <algorithm>
#include <array>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <tuple>

#include <fmt/format.h>

#include "reports/base64.hpp"
#include "reports/escape.hpp"
#include "reports/html_parts.hpp"

namespace glassay::reports::html {
namespace {

// Bigger images are linked instead of embedded, to keep a page loadable.
constexpr std::uintmax_t kMaxEmbeddedBytes = 16u << 20;

// Images of a case in the order a reader compares them: what was expected, what was drawn, where
// they differ. Other names follow alphabetically.
constexpr std::array<std::string_view, 7> kImageOrder = {
    "expected", "reference", "actual", "error", "difference", "diff", "mask"};
constexpr int kUnknownRank = static_cast<int>(kImageOrder.size());

std::uint32_t bigEndian32(std::string_view b) {
    return (std::uint32_t(std::uint8_t(b[0])) << 24) | (std::uint32_t(std::uint8_t(b[1])) << 16) |
           (std::uint32_t(std::uint8_t(b[2])) << 8) | std::uint32_t(std::uint8_t(b[3]));
}

// What the image shows, under its name and size.
std::string captionText(const Figure& f) {
    return f.caption.empty() ? "" : "<span class=\"what\">" + escapeHtml(f.caption) + "</span>";
}

}  // namespace

bool endsWith(std::string_view s, std::string_view suffix) {
    const auto lower = [](char ch) { return ch >= 'A' && ch <= 'Z' ? char(ch - 'A' + 'a') : ch; };
    return s.size() >= suffix.size() && std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(),
                                                   [&](char a, char b) { return a == lower(b); });
}

// Checking the signature means that only real PNG data is ever embedded under image/png.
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

void sortImageNames(std::vector<std::string>& names) {
    const std::set<std::string> all(names.begin(), names.end());
    // (unknown, suffix, rank): the suffix is "" for a plain name and for one whose set has no
    // actual; names imageRank does not know come after every set.
    using Key = std::tuple<bool, std::string, int>;
    const auto key = [&](const std::string& name) {
        if (const int rank = imageRank(name); rank < kUnknownRank) return Key{false, "", rank};
        const auto underscore = name.find('_');
        if (underscore != std::string::npos) {
            const std::string suffix = name.substr(underscore + 1);
            const int rank = imageRank(std::string_view(name).substr(0, underscore));
            if (rank < kUnknownRank && all.contains("actual_" + suffix))
                return Key{false, suffix, rank};
        }
        return Key{true, "", kUnknownRank};
    };
    std::sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
        const Key ka = key(a), kb = key(b);
        return ka != kb ? ka < kb : a < b;
    });
}

int initialZoom(int largestSide) {
    for (const int zoom : {8, 4, 2})
        if (largestSide * zoom <= 256) return zoom;
    return 1;
}

void appendFigure(std::string& out, const Figure& f, int zoom) {
    if (!f.png) {
        const std::string file =
            f.link ? fmt::format("<a href=\"{}\">{}</a>", encodeUrlPath(f.relative),
                                 escapeHtml(f.relative))
                   : fmt::format("<code>{}</code>", escapeHtml(f.relative));
        fmt::format_to(std::back_inserter(out),
                       "<figure><div class=\"placeholder\">not embedded: missing, unreadable or "
                       "too large</div><figcaption>{}: {}{}</figcaption></figure>\n",
                       escapeHtml(f.name), file, captionText(f));
        return;
    }
    // width/height start at the initial zoom so the page reads well even without script.
    fmt::format_to(std::back_inserter(out),
                   "<figure><img class=\"artifact\" alt=\"{0}\" title=\"{0}: click to zoom\" "
                   "width=\"{1}\" height=\"{2}\" data-w=\"{3}\" data-h=\"{4}\" "
                   "src=\"data:image/png;base64,{5}\"><figcaption>{0} &middot; {3}&times;{4}"
                   "{6}</figcaption></figure>\n",
                   escapeHtml(f.name), f.png->width * zoom, f.png->height * zoom, f.png->width,
                   f.png->height, base64Encode(f.png->bytes), captionText(f));
}

void appendFigures(std::string& out, const std::vector<Figure>& figures) {
    if (figures.empty()) return;
    int largestSide = 1;
    for (const Figure& f : figures)
        if (f.png) largestSide = std::max({largestSide, f.png->width, f.png->height});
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

}  // namespace glassay::reports::html
