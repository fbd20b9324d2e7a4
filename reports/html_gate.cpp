// The gate's view of index.html, shown first: what fails the gate, what is flaky (listed
// prominently because a flake passes the gate and is otherwise forgotten), what the baseline
// expected, and the rest; each case with the reason the gate gave.
#include <algorithm>
#include <functional>
#include <iterator>
#include <map>

#include <fmt/format.h>

#include "reports/escape.hpp"
#include "reports/gate_text.hpp"
#include "reports/html_parts.hpp"

namespace glassay::reports::html {
namespace {

struct Listed {
    const CaseResult* c;
    std::size_t index;  // in report order, for the anchor
};

void appendAttempts(std::string& out, const CaseResult& c) {
    const std::vector<Attempt>& attempts = c.attempts;
    // One attempt says nothing the case's own status and message do not; identical ones say it
    // once, so that a retried failure does not show its message four times.
    if (attempts.size() <= 1) return;
    if (attemptsIdentical(attempts)) {
        fmt::format_to(std::back_inserter(out), "<p class=\"attempts identical\">{}</p>\n",
                       escapeHtml(identicalAttemptsLine(c)));
        return;
    }
    fmt::format_to(std::back_inserter(out),
                   "<table class=\"attempts\"><caption>Attempts ({})</caption><thead><tr>"
                   "<th>#</th><th>status</th><th>duration</th><th>message</th></tr></thead>"
                   "<tbody>",
                   attempts.size());
    for (std::size_t i = 0; i < attempts.size(); ++i) {
        fmt::format_to(std::back_inserter(out), "<tr><td>{}</td><td>", i + 1);
        appendStatusBadge(out, attempts[i].status);
        fmt::format_to(std::back_inserter(out), "</td><td>{}</td><td>{}</td></tr>",
                       formatSeconds(attempts[i].duration_s),
                       escapeHtml(firstLine(attempts[i].message)));
    }
    out += "</tbody></table>\n";
}

// Under a case of the gate's view: each rule that fails the gate and each quality regression,
// one line, so that they are seen before the case's own block.
void appendRegressionLines(std::string& out, const CaseResult& c) {
    for (const RuleResult* r : failingRules(c)) {
        out += "<div class=\"gate-rule\">";
        appendStatusBadge(out, r->status);
        fmt::format_to(std::back_inserter(out), " <code>{}</code>{}{}</div>",
                       escapeHtml(ruleId(c.id, r->name)), r->message.empty() ? "" : ": ",
                       escapeHtml(firstLine(r->message)));
    }
    for (const QualityRegression& q : c.regressions)
        fmt::format_to(std::back_inserter(out),
                       "<div class=\"gate-rule quality-regression\"><strong>quality regression"
                       "</strong> <code>{}</code>: {}</div>",
                       escapeHtml(regressionRow(c.id, q)), escapeHtml(q.describe()));
}

void appendItem(std::string& out, const Listed& l, bool full) {
    const CaseResult& c = *l.c;
    fmt::format_to(std::back_inserter(out), "<li class=\"gate-item status-{}\">",
                   toString(c.status));
    appendStatusBadge(out, c.status);
    fmt::format_to(std::back_inserter(out), " <a class=\"gate-id\" href=\"#{}\">{}</a>",
                   caseAnchor(l.index), escapeHtml(c.id));
    // In the long tail a sentence is shown only when the gate actually said something.
    const std::string why = full ? gateSentence(c) : c.gate;
    if (!why.empty())
        fmt::format_to(std::back_inserter(out), "<div class=\"gate-why\">{}</div>",
                       escapeHtml(why));
    if (!c.baseline.empty())
        fmt::format_to(std::back_inserter(out),
                       "<div class=\"gate-baseline\">baseline: <code>{}</code></div>",
                       escapeHtml(c.baseline));
    if (full && !c.message.empty())
        fmt::format_to(std::back_inserter(out), "<div class=\"gate-message\">{}</div>",
                       escapeHtml(firstLine(c.message)));
    if (full) appendRegressionLines(out, c);
    if (full) appendAttempts(out, c);
    out += "</li>\n";
}

void appendGroup(std::string& out, std::string_view cls, std::string_view title,
                 std::string_view note, const std::vector<Listed>& items) {
    fmt::format_to(std::back_inserter(out),
                   "<div class=\"gate-group {}\"><h3>{} <span class=\"count\">({})</span></h3>",
                   cls, title, items.size());
    appendNote(out, note);
    if (!appendNoneIfEmpty(out, items.size())) {
        out += "<ul class=\"gate-list\">\n";
        for (const Listed& l : items) appendItem(out, l, true);
        out += "</ul>\n";
    }
    out += "</div>\n";
}

std::string jsonText(const nlohmann::json& v) {
    return v.is_string() ? v.get<std::string>()
                         : v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// How the gate was set up (RunResults::gate), shown generically so that a new key appears
// without a change here; the known keys get readable names.
void appendSetup(std::string& out, const nlohmann::json& gate) {
    if (!gate.is_object() || gate.empty()) return;
    static const std::map<std::string, std::string> kNames = {
        {"baseline", "Baseline"},
        {"skips", "Skips"},
        {"flakes", "Flakes"},
        {"retries", "Retries"},
        {"shard", "Shard"},
        {"stale", "Stale baseline lines"},
        {"timeout_retries_stopped_at", "Timeouts not retried after (the driver looked wedged)"}};
    out += "<dl class=\"facts gate-setup\">";
    for (const auto& [key, value] : gate.items()) {
        const auto name = kNames.find(key);
        fmt::format_to(std::back_inserter(out), "<dt>{}</dt><dd>",
                       escapeHtml(name == kNames.end() ? key : name->second));
        if (value.is_array()) {
            if (value.empty()) out += "none";
            std::string items;
            for (const auto& element : value)
                fmt::format_to(std::back_inserter(items), "<li><code>{}</code></li>",
                               escapeHtml(jsonText(element)));
            if (!items.empty()) out += "<ul class=\"plain\">" + items + "</ul>";
        } else {
            out += orDash(jsonText(value));
        }
        out += "</dd>";
    }
    out += "</dl>\n";
}

}  // namespace

void appendGateDetails(std::string& out, const CaseResult& c) {
    if (c.gate.empty() && c.baseline.empty() && c.attempts.size() <= 1) return;
    fmt::format_to(std::back_inserter(out),
                   "<div class=\"gate-box\"><p class=\"gate-why\"><strong>Gate:</strong> {}</p>\n",
                   escapeHtml(gateSentence(c)));
    if (!c.baseline.empty())
        fmt::format_to(
            std::back_inserter(out),
            "<p class=\"gate-baseline\"><strong>Baseline:</strong> <code>{}</code></p>\n",
            escapeHtml(c.baseline));
    appendAttempts(out, c);
    out += "</div>\n";
}

void appendGate(std::string& out, const RunResults& r,
                const std::vector<const CaseResult*>& ordered) {
    std::vector<Listed> unexpected, flaky, expected, rest;
    std::map<Status, int> restCounts;
    for (std::size_t i = 0; i < ordered.size(); ++i) {
        const Status s = ordered[i]->status;
        auto& group = failsGate(*ordered[i])      ? unexpected
                      : isFlaky(s)                ? flaky
                      : s == Status::ExpectedFail ? expected
                                                  : rest;
        group.push_back({ordered[i], i});
        if (&group == &rest) ++restCounts[s];
    }

    const std::string inside = insideCounts(r);
    out += "<section class=\"panel\" id=\"gate\">\n<h2>Gate</h2>\n";
    if (!unexpected.empty())
        fmt::format_to(std::back_inserter(out),
                       "<p class=\"gate-verdict status-fail\">The gate fails: {} unexpected "
                       "result{}{}.</p>\n",
                       unexpected.size(), unexpected.size() == 1 ? "" : "s",
                       inside.empty() ? "" : ", with " + escapeHtml(inside));
    else if (!flaky.empty())
        fmt::format_to(std::back_inserter(out),
                       "<p class=\"gate-verdict status-flake\">The gate passes, with {} flaky "
                       "case{} to look at.</p>\n",
                       flaky.size(), flaky.size() == 1 ? "" : "s");
    else
        out += "<p class=\"gate-verdict status-pass\">The gate passes.</p>\n";
    appendSetup(out, r.gate);

    appendGroup(out, "gate-unexpected", "Unexpected results",
                "Fail, crash, timeout, a pass the baseline does not expect, a failing rule the "
                "baseline does not list, or a quality regression against an earlier run: these "
                "fail the gate.",
                unexpected);
    appendGroup(out, "gate-flakes", "Flakes",
                "Failed, then passed on a retry or matched the flakes list: they do not fail the "
                "gate, but each one is a bug that is only hiding.",
                flaky);
    appendGroup(out, "gate-expected", "Expected failures",
                "Ended as the baseline lists them: they do not fail the gate.", expected);

    std::string counts;
    for (const auto& [status, n] : restCounts)
        fmt::format_to(std::back_inserter(counts), "{}{} {}", counts.empty() ? "" : " &middot; ",
                       toString(status), n);
    fmt::format_to(std::back_inserter(out),
                   "<details class=\"gate-group gate-rest\"><summary><h3>Everything else "
                   "<span class=\"count\">({})</span></h3> <span class=\"gate-note\">{}</span>"
                   "</summary>\n",
                   rest.size(), counts.empty() ? "none" : counts);
    if (!rest.empty()) {
        out += "<ul class=\"gate-list compact\">\n";
        for (const Listed& l : rest) appendItem(out, l, false);
        out += "</ul>\n";
    }
    out += "</details>\n</section>\n";
}

}  // namespace glassay::reports::html
