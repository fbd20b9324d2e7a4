// The stdout summary of `glassay compare`: one counts line, then one line per change, so that a
// CI log shows the verdict at the top and each line can be grepped by its first word.
#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "reports/compare.hpp"
#include "reports/escape.hpp"

namespace glassay::reports {
namespace {

// Driver strings and messages can hold anything; a terminal must get plain text.
std::string safe(std::string_view s) {
    return quoteForMessage(s, 240);
}

std::string statusText(const std::optional<Status>& s) {
    return s ? std::string(toString(*s)) : "absent";
}

std::string plural(std::size_t n, std::string_view one, std::string_view many) {
    return fmt::format("{} {}", n, n == 1 ? one : many);
}

// "regression ID: old -> new: message"; the message is the one that explains the new state, or
// else what used to be wrong ("was: ..."), which is how a fix explains itself.
void appendTransition(std::string& out, std::string_view kind, const CaseChange& c) {
    std::string message;
    if (!c.newMessage.empty())
        message = ": " + safe(c.newMessage);
    else if (!c.oldMessage.empty())
        message = " (was: " + safe(c.oldMessage) + ")";
    fmt::format_to(std::back_inserter(out), "{} {}: {} -> {}{}\n", kind, safe(c.id),
                   statusText(c.oldStatus), statusText(c.newStatus), message);
}

void appendPresence(std::string& out, std::string_view kind, const CaseChange& c) {
    const std::optional<Status>& status = c.newStatus ? c.newStatus : c.oldStatus;
    const std::string& message = c.newStatus ? c.newMessage : c.oldMessage;
    fmt::format_to(std::back_inserter(out), "{} {}: {}{}{}\n", kind, safe(c.id), statusText(status),
                   message.empty() ? "" : ": ", safe(message));
}

std::string number(double v) {
    return fmt::format("{:.6g}", v);  // fmt spells non-finite values nan, inf, -inf
}

}  // namespace

std::string renderCompareText(const Comparison& c) {
    std::string out;
    fmt::format_to(
        std::back_inserter(out),
        "compare: {}, {}, {}, {} new, {} removed, {}, {} reclassified, {}, {} beyond {} %; "
        "{} of {} cases unchanged\n",
        plural(c.regressions.size(), "regression", "regressions"),
        plural(c.quality.size(), "quality regression", "quality regressions"),
        plural(c.fixes.size(), "fix", "fixes"), c.added.size(), c.removed.size(),
        plural(c.coverage.size(), "coverage change", "coverage changes"), c.reclassified.size(),
        plural(c.environment.size(), "environment difference", "environment differences"),
        plural(c.drifts.size(), "metric drift", "metric drifts"), number(c.threshold * 100),
        c.unchanged, c.newCases);
    for (const CaseChange& x : c.regressions) appendTransition(out, "regression", x);
    for (const QualityChange& q : c.quality)
        fmt::format_to(std::back_inserter(out), "quality regression {}: {}\n", safe(q.id),
                       safe(q.regression.describe()));
    for (const CaseChange& x : c.fixes) appendTransition(out, "fix", x);
    for (const CaseChange& x : c.coverage) appendTransition(out, "coverage", x);
    for (const CaseChange& x : c.reclassified) appendTransition(out, "reclassified", x);
    for (const CaseChange& x : c.added) appendPresence(out, "new", x);
    for (const CaseChange& x : c.removed) appendPresence(out, "removed", x);
    for (const FieldChange& f : c.environment.fields)
        fmt::format_to(std::back_inserter(out), "environment {}: {} -> {}\n", safe(f.field),
                       safe(f.oldValue), safe(f.newValue));
    for (const std::string& e : c.environment.extensionsAdded)
        fmt::format_to(std::back_inserter(out), "environment extension added: {}\n", safe(e));
    for (const std::string& e : c.environment.extensionsRemoved)
        fmt::format_to(std::back_inserter(out), "environment extension removed: {}\n", safe(e));
    for (const MetricDrift& d : c.drifts) {
        std::string change;
        if (std::isnan(d.change))
            change = "";
        else if (d.absolute)
            change = fmt::format(" ({:+.6g}, absolute: was 0)", d.change);
        else
            change = fmt::format(" ({:+.1f} %)", d.change * 100);
        fmt::format_to(std::back_inserter(out), "drift {} {}: {} -> {}{}\n", safe(d.id),
                       safe(d.metric), number(d.oldValue), number(d.newValue), change);
    }
    return out;
}

}  // namespace glassay::reports
