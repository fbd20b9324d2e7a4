// index.html: one self-contained page (inline style and script, images as data: URIs) that opens
// offline. Everything that comes from the driver, the results or the file system is escaped, and
// a Content-Security-Policy with a per-file nonce stops any markup that slipped through from
// running script or loading anything from outside.
#include <algorithm>
#include <type_traits>

#include <fmt/format.h>

#include "reports/escape.hpp"
#include "reports/gate_text.hpp"
#include "reports/html_parts.hpp"
#include "reports/writers.hpp"

namespace glassay::reports {
namespace {

using html::orDash;

void appendFact(std::string& out, std::string_view name, std::string_view value) {
    fmt::format_to(std::back_inserter(out), "<dt>{}</dt><dd>{}</dd>", name, orDash(value));
}

void appendBanner(std::string& out, const RunResults& r) {
    const std::map<Status, int> counts = r.summary();
    const auto countIf = [&](auto predicate) {
        int n = 0;
        for (const auto& [status, count] : counts)
            if (predicate(status)) n += count;
        return n;
    };
    // The verdict is the gate's: what makes `glassay run` exit 1, a failing rule or a quality
    // regression of a case included.
    const auto failures = std::count_if(r.cases.begin(), r.cases.end(), failsGate);
    std::string_view verdict = "passed", statusClass = "pass";
    if (r.cases.empty()) {
        verdict = "no cases", statusClass = "skip";
    } else if (failures > 0) {
        verdict = "failed", statusClass = "fail";
    } else if (countIf(isFlaky) > 0) {
        verdict = "passed with flakes", statusClass = "flake";
    } else if (counts.at(Status::Warn) > 0) {
        verdict = "passed with warnings", statusClass = "warn";
    }
    const Environment& e = r.environment;
    fmt::format_to(std::back_inserter(out),
                   "<header class=\"top\"><div class=\"brand\">glassay</div>"
                   "<div class=\"headline\"><h1>Conformance report</h1><p class=\"sub\">"
                   "{} &middot; {} &middot; started {}</p></div>"
                   "<div class=\"verdict status-{}\">{}</div></header>\n",
                   orDash(e.gl_renderer), orDash(e.backend), orDash(e.started), statusClass,
                   verdict);
}

// The sentence that says what to look at first, linking the case it names.
void appendFirstLook(std::string& out, const RunResults& r,
                     const std::vector<const CaseResult*>& ordered) {
    const FirstLook look = firstLook(r);
    std::string named = escapeHtml(look.caseId);
    for (std::size_t i = 0; i < ordered.size() && !look.caseId.empty(); ++i)
        if (ordered[i]->id == look.caseId) {
            named = fmt::format("<a href=\"#{}\">{}</a>", html::caseAnchor(i), named);
            break;
        }
    fmt::format_to(std::back_inserter(out),
                   "<p class=\"first-look status-{}\" id=\"first-look\">{}{}{}</p>\n",
                   toString(look.status), escapeHtml(look.lead), named, escapeHtml(look.detail));
}

void appendSummary(std::string& out, const RunResults& r,
                   const std::vector<const CaseResult*>& ordered,
                   const std::vector<Status>& statuses) {
    out += "<section class=\"panel\" id=\"summary\">\n<h2>Summary</h2>\n<div class=\"tiles\">";
    fmt::format_to(std::back_inserter(out),
                   "<div class=\"tile\"><span class=\"n\">{}</span><span class=\"label\">cases"
                   "</span></div>",
                   r.cases.size());
    const std::map<Status, int> counts = r.summary();
    for (const Status status : statuses)
        fmt::format_to(std::back_inserter(out),
                       "<div class=\"tile status-{0}{1}\"><span class=\"n\">{2}</span>"
                       "<span class=\"label\">{0}</span></div>",
                       toString(status), counts.at(status) == 0 ? " zero" : "", counts.at(status));
    fmt::format_to(std::back_inserter(out),
                   "<div class=\"tile\"><span class=\"n\">{}</span><span class=\"label\">duration"
                   "</span></div></div>\n<dl class=\"facts\">",
                   html::formatSeconds(r.environment.duration_s));
    appendFact(out, "Backend", r.environment.backend);
    appendFact(out, "Renderer", r.environment.gl_renderer);
    appendFact(out, "GL version", r.environment.gl_version);
    if (r.images == "failing")
        appendFact(out, "Images", "kept for the cases that did not pass (--images failing)");
    if (r.images == "none") appendFact(out, "Images", "none kept (--images none)");
    out += "</dl>\n";

    std::string failing;
    for (std::size_t i = 0; i < ordered.size() && failsGate(*ordered[i]); ++i)
        fmt::format_to(std::back_inserter(failing), "<a href=\"#{}\">{}</a> ", html::caseAnchor(i),
                       escapeHtml(ordered[i]->id));
    if (!failing.empty())
        fmt::format_to(std::back_inserter(out),
                       "<p class=\"failing\"><strong>Failing:</strong> {}</p>\n", failing);
    out += "</section>\n";
}

// A field of a shard's environment as text; "" when absent or not a string or number, since the
// shards' entries are copied verbatim from their results.json files.
std::string shardField(const nlohmann::json& shard, std::string_view key) {
    const auto it = shard.find(key);
    if (it == shard.end()) return "";
    if (it->is_string()) return it->get<std::string>();
    if (it->is_number()) return html::formatNumber(it->get<double>());
    return "";
}

// A merged report: which machines ran which part, so a surprise can be traced to one shard.
void appendShards(std::string& out, const nlohmann::json& shards) {
    if (!shards.is_array() || shards.empty()) return;
    fmt::format_to(std::back_inserter(out),
                   "<h3 class=\"sub\">Shards ({})</h3>\n<table class=\"shards\"><thead><tr>"
                   "<th>shard</th><th>renderer</th><th>GL version</th><th>glassay</th>"
                   "<th>host</th><th>started</th><th>duration</th></tr></thead><tbody>\n",
                   shards.size());
    for (std::size_t i = 0; i < shards.size(); ++i) {
        const nlohmann::json& s = shards[i].is_object() ? shards[i] : nlohmann::json::object();
        const std::string shard = shardField(s, "shard");
        const auto duration = s.find("duration_s");
        fmt::format_to(std::back_inserter(out),
                       "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
                       "<td>{}</td></tr>\n",
                       shard.empty() ? std::to_string(i + 1) : escapeHtml(shard),
                       orDash(shardField(s, "gl_renderer")), orDash(shardField(s, "gl_version")),
                       orDash(shardField(s, "glassay_version")), orDash(shardField(s, "host")),
                       orDash(shardField(s, "started")),
                       duration != s.end() && duration->is_number()
                           ? html::formatSeconds(duration->get<double>())
                           : "-");
    }
    out += "</tbody></table>\n";
}

// Each API's context: its version and renderer, or why the backend made none; and its extensions,
// which differ between the APIs of one driver.
void appendApis(std::string& out, const nlohmann::json& apis) {
    if (!apis.is_array() || apis.size() < 2) return;
    out +=
        "<h3 class=\"sub\">Contexts per API</h3>\n<table class=\"apis\"><thead><tr><th>API</th>"
        "<th>GL version</th><th>renderer</th><th>extensions</th></tr></thead><tbody>\n";
    for (const nlohmann::json& a : apis) {
        if (!a.is_object()) continue;
        const std::string api = orDash(shardField(a, "api"));
        if (!a.value("available", true)) {
            fmt::format_to(std::back_inserter(out),
                           "<tr><td>{}</td><td colspan=\"3\">no context: {}</td></tr>\n", api,
                           orDash(shardField(a, "reason")));
            continue;
        }
        std::string list;
        const auto ext = a.find("extensions");
        std::size_t count = 0;
        if (ext != a.end() && ext->is_array()) {
            for (const auto& e : *ext)
                if (e.is_string()) {
                    list += "<li><code>" + escapeHtml(e.get<std::string>()) + "</code></li>";
                    ++count;
                }
        }
        fmt::format_to(std::back_inserter(out),
                       "<tr><td>{}</td><td>{}</td><td>{}</td><td><details><summary>{}</summary>"
                       "<ul class=\"extensions\">{}</ul></details></td></tr>\n",
                       api, orDash(shardField(a, "gl_version")),
                       orDash(shardField(a, "gl_renderer")), count, list);
    }
    out += "</tbody></table>\n";
}

void appendEnvironment(std::string& out, const Environment& e) {
    out +=
        "<section class=\"panel\" id=\"environment\">\n<h2>Environment</h2>\n<dl class=\"facts\">";
    // The driver's own answers first, then how, where and when the run happened.
    for (const bool driver : {true, false}) {
        forEachField(e, [&](const EnvironmentField& f, const auto& value) {
            using Value = std::decay_t<decltype(value)>;
            if (f.label.empty() || (f.origin == FieldOrigin::Driver) != driver) return;
            if constexpr (std::is_same_v<Value, std::string>) appendFact(out, f.label, value);
            if constexpr (std::is_same_v<Value, double>)
                appendFact(out, f.label, html::formatSeconds(value));
        });
    }
    out += "</dl>\n";

    if (e.limits.is_object() && !e.limits.empty()) {
        out += "<h3 class=\"sub\">Limits</h3>\n<table class=\"kv\">";
        for (const auto& [name, value] : e.limits.items()) {
            const std::string shown =
                value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
            fmt::format_to(std::back_inserter(out), "<tr><td>{}</td><td>{}</td></tr>",
                           escapeHtml(name), escapeHtml(shown));
        }
        out += "</table>\n";
    }

    std::vector<std::string> extensions = e.extensions;
    std::sort(extensions.begin(), extensions.end());
    fmt::format_to(std::back_inserter(out),
                   "<details class=\"extensions-box\"><summary>Extensions ({})</summary>"
                   "<ul class=\"extensions\">",
                   extensions.size());
    for (const std::string& ext : extensions)
        fmt::format_to(std::back_inserter(out), "<li><code>{}</code></li>", escapeHtml(ext));
    out += "</ul></details>\n";
    appendApis(out, e.apis);
    appendShards(out, e.shards);
    out += "</section>\n";
}

}  // namespace

std::string renderHtml(const RunResults& r, const std::filesystem::path& dir) {
    const std::string nonce = html::makeNonce();
    const std::vector<const CaseResult*> ordered = html::casesInReportOrder(r);
    const std::vector<Status> statuses = html::shownStatuses(r);
    std::string out;
    html::appendHead(out, nonce, "glassay report: " + orDash(r.environment.gl_renderer),
                     html::styleSheet());
    out += "<body>\n";
    appendBanner(out, r);
    out += "<main>\n";
    appendFirstLook(out, r, ordered);
    html::appendGate(out, r, ordered);
    appendSummary(out, r, ordered, statuses);
    html::appendMatrix(out, r, statuses);
    html::appendChoices(out, r);
    appendEnvironment(out, r.environment);
    html::appendCases(out, ordered, dir, statuses);
    html::appendFoot(out,
                     fmt::format("glassay {} &middot; <a href=\"results.json\">results.json</a> "
                                 "&middot; <a href=\"junit.xml\">junit.xml</a>",
                                 orDash(r.environment.glassay_version)),
                     nonce, html::script());
    return out;
}

void writeHtml(const std::filesystem::path& dir, const RunResults& r) {
    writeFileAtomically(dir / "index.html", renderHtml(r, dir));
}

}  // namespace glassay::reports
