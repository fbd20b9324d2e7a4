// The conformance matrix of index.html: a run with several APIs first gets one table of
// features by API, each cell a summary linking to that API's table; then one table per API of
// features by status (a desktop-only run has just the one, without a heading of its own).
#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "core/features.hpp"
#include "reports/escape.hpp"
#include "reports/html_parts.hpp"

namespace glassay::reports::html {
std::vector<std::string> matrixFeatures(const RunResults& r) {
    std::vector<std::string> features(std::begin(core::kFeatures), std::end(core::kFeatures));
    std::vector<std::string> others;
    for (const CaseResult& c : r.cases) {
        if (std::find(features.begin(), features.end(), c.feature) == features.end() &&
            std::find(others.begin(), others.end(), c.feature) == others.end())
            others.push_back(c.feature);
    }
    std::sort(others.begin(), others.end());
    features.insert(features.end(), others.begin(), others.end());
    return features;
}

namespace {

// The APIs glassay knows, in the order the matrix shows them.
constexpr std::string_view kKnownApis[] = {"gl", "gles1", "gles3", "glcore"};

int apiRank(const std::string& api) {
    const auto it = std::find(std::begin(kKnownApis), std::end(kKnownApis), api);
    return static_cast<int>(it - std::begin(kKnownApis));
}

}  // namespace

std::vector<std::string> matrixApis(const RunResults& r) {
    std::vector<std::string> apis;
    for (const CaseResult& c : r.cases)
        if (std::find(apis.begin(), apis.end(), c.api) == apis.end()) apis.push_back(c.api);
    std::stable_sort(apis.begin(), apis.end(), [](const std::string& a, const std::string& b) {
        return apiRank(a) < apiRank(b);
    });
    if (apis.empty()) apis.push_back("gl");
    return apis;
}

namespace {

// How the matrix names an API: its name, then what it is ("gles3: OpenGL ES 3.x").
std::string apiTitle(const std::string& api) {
    if (api == "gl") return "gl: desktop OpenGL, compatibility profile";
    if (api == "gles1") return "gles1: OpenGL ES 1.1";
    if (api == "gles3") return "gles3: OpenGL ES 3.x";
    if (api == "glcore") return "glcore: desktop OpenGL, core profile";
    return api;
}

// The cases of one API, by status; of one feature, or of all of them where `feature` is null.
std::map<Status, int> countsOf(const RunResults& r, const std::string& api,
                               const std::string* feature) {
    std::map<Status, int> counts;
    for (const CaseResult& c : r.cases)
        if (c.api == api && (feature == nullptr || c.feature == *feature)) ++counts[c.status];
    return counts;
}

// One cell of the table by API, its parts joined by " &middot; ": "31 pass", "30 pass &middot;
// 1 warn" (green: nothing fails the gate), "1 fail &middot; 1 crash of 31" (red: what fails the
// gate, by name, of the cases that ran), then "&middot; 2 skipped" where some did not run;
// "skipped (3)" (grey) where none ran; "not run" where there is no case.
void appendApiCell(std::string& out, const std::map<Status, int>& counts, const std::string& api,
                   const std::string& what, std::string_view hrefPrefix) {
    int total = 0, skipped = 0, failing = 0;
    std::string passing, failures;
    for (const auto& [status, n] : counts) {
        total += n;
        if (status == Status::Skip) skipped += n;
    }
    for (const Status s : kAllStatuses) {
        const auto it = counts.find(s);
        if (it == counts.end() || it->second == 0 || s == Status::Skip) continue;
        std::string& part = isFailure(s) ? failures : passing;
        if (isFailure(s)) failing += it->second;
        fmt::format_to(std::back_inserter(part), "{}{} {}", part.empty() ? "" : " &middot; ",
                       it->second, toString(s));
    }
    const int ran = total - skipped;
    std::string text, cls;
    if (total == 0) {
        text = "not run", cls = "zero";
    } else if (ran == 0) {
        text = fmt::format("skipped ({})", skipped), cls = "cell status-skip";
    } else {
        text = failing > 0 ? fmt::format("{} of {}", failures, ran) : passing;
        if (skipped > 0) text += fmt::format(" &middot; {} skipped", skipped);
        cls = failing > 0 ? "cell status-fail" : "cell status-pass";
    }
    fmt::format_to(std::back_inserter(out),
                   "<td class=\"{}\" title=\"{} on {}\"><a href=\"{}matrix-{}\">{}</a></td>", cls,
                   escapeHtml(what), escapeHtml(api), hrefPrefix, escapeHtml(api), text);
}

}  // namespace

void appendApiTable(std::string& out, const RunResults& r, const std::vector<std::string>& apis,
                    std::string_view hrefPrefix, std::string_view tableId) {
    out += "<table class=\"matrix by-api\"";
    if (!tableId.empty()) fmt::format_to(std::back_inserter(out), " id=\"{}\"", tableId);
    out += "><thead><tr><th>Feature</th>";
    for (const std::string& api : apis)
        fmt::format_to(std::back_inserter(out),
                       "<th class=\"api\"><abbr title=\"{}\">{}</abbr></th>",
                       escapeHtml(apiTitle(api)), escapeHtml(api));
    out += "</tr></thead>\n<tbody>\n";
    for (const std::string& feature : matrixFeatures(r)) {
        fmt::format_to(std::back_inserter(out), "<tr><th>{}</th>", orDash(feature));
        for (const std::string& api : apis)
            appendApiCell(out, countsOf(r, api, &feature), api, feature, hrefPrefix);
        out += "</tr>\n";
    }
    out += "<tr class=\"all\"><th>all features</th>";
    for (const std::string& api : apis)
        appendApiCell(out, countsOf(r, api, nullptr), api, "all features", hrefPrefix);
    out += "</tr>\n</tbody></table>\n";
}

namespace {

// One API's features by status.
void appendMatrixTable(std::string& out, const RunResults& r, const std::vector<Status>& statuses,
                       const std::string& api) {
    out += "<table class=\"matrix\"><thead><tr><th>Feature</th>";
    for (const Status s : statuses)
        fmt::format_to(std::back_inserter(out), "<th>{}</th>", toString(s));
    out += "<th>total</th></tr></thead>\n<tbody>\n";
    for (const std::string& feature : matrixFeatures(r)) {
        std::map<Status, int> counts = countsOf(r, api, &feature);
        int total = 0;
        for (const auto& [status, n] : counts) total += n;
        fmt::format_to(std::back_inserter(out), "<tr><th>{}</th>", orDash(feature));
        for (const Status s : statuses) {
            const int n = counts[s];
            if (n == 0)
                out += "<td class=\"zero\">0</td>";
            else
                fmt::format_to(std::back_inserter(out), "<td class=\"count status-{}\">{}</td>",
                               toString(s), n);
        }
        fmt::format_to(std::back_inserter(out), "<td class=\"total{}\">{}</td></tr>\n",
                       total == 0 ? " zero" : "", total == 0 ? "not run" : std::to_string(total));
    }
    out += "</tbody></table>\n";
}

}  // namespace

void appendMatrix(std::string& out, const RunResults& r, const std::vector<Status>& statuses) {
    out += "<section class=\"panel\" id=\"matrix\">\n<h2>Conformance matrix</h2>\n";
    const std::vector<std::string> apis = matrixApis(r);
    const bool desktopOnly = apis.size() == 1 && apis.front() == "gl";
    if (!desktopOnly) appendApiTable(out, r, apis, "#", "matrix-apis");
    for (const std::string& api : apis) {
        if (!desktopOnly)
            fmt::format_to(std::back_inserter(out), "<h3 class=\"sub\" id=\"matrix-{}\">{}</h3>\n",
                           escapeHtml(api), escapeHtml(apiTitle(api)));
        appendMatrixTable(out, r, statuses, api);
    }
    out += "</section>\n";
}

}  // namespace glassay::reports::html
