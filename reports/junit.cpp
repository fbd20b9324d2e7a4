// junit.xml for CI dashboards: one <testsuite> named "glassay", one <testcase> per case (its
// rules are lines of its text, not testcases of their own).
// What fails the gate is a <failure> (type tells fail, crash, timeout and unexpected_pass apart);
// warn, expected_fail, known_flake and flake pass and carry their message and the gate's reason
// in <system-out>; skip is <skipped>.
#include <cmath>
#include <type_traits>

#include <fmt/format.h>

#include "reports/escape.hpp"
#include "reports/gate_text.hpp"
#include "reports/writers.hpp"

namespace glassay::reports {
namespace {

// JUnit readers expect plain seconds; a non-finite duration would make the attribute unparsable.
std::string seconds(double s) {
    return fmt::format("{:.3f}", std::isfinite(s) && s > 0 ? s : 0.0);
}

void appendProperty(std::string& out, std::string_view name, std::string_view value) {
    fmt::format_to(std::back_inserter(out), "      <property name=\"{}\" value=\"{}\"/>\n",
                   escapeXmlAttribute(name), escapeXmlAttribute(value));
}

// Every text field of the environment, under its results.json name, then the other APIs'
// contexts as "gles1.gl_version" and the like ("gles1.reason" where there was none).
void appendProperties(std::string& out, const Environment& e) {
    out += "    <properties>\n";
    forEachField(e, [&](const EnvironmentField& f, const auto& value) {
        if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::string>)
            appendProperty(out, f.key, value);
    });
    for (const nlohmann::json& a : e.apis) {
        const auto api = a.is_object() ? a.find("api") : a.end();
        if (api == a.end() || !api->is_string() || *api == e.api) continue;
        for (const char* key : {"gl_vendor", "gl_renderer", "gl_version", "reason"}) {
            const auto v = a.find(key);
            if (v != a.end() && v->is_string())
                appendProperty(out, api->get<std::string>() + "." + key, v->get<std::string>());
        }
    }
    out += "    </properties>\n";
}

// Every attempt, one per line, for a case that ran more than once: a CI dashboard shows only
// this file, and a flake is explained by its attempts. Identical attempts make one line.
std::string attemptLines(const CaseResult& c) {
    if (c.attempts.size() <= 1) return "";
    if (attemptsIdentical(c.attempts)) return "\n" + identicalAttemptsLine(c);
    std::string out = "\nattempts:";
    for (std::size_t i = 0; i < c.attempts.size(); ++i) {
        const Attempt& a = c.attempts[i];
        fmt::format_to(std::back_inserter(out), "\n  {}: {} ({} s){}{}", i + 1, toString(a.status),
                       seconds(a.duration_s), a.message.empty() ? "" : ": ", firstLine(a.message));
    }
    return out;
}

// The rules that fail the gate and the quality regressions, one line each: a dashboard shows
// only this file, and its testcases are the cases alone (a row per rule would count twice).
std::string ruleLines(const CaseResult& c) {
    std::string out;
    for (const RuleResult& r : c.rules)
        if (isFailure(r.status))
            fmt::format_to(std::back_inserter(out), "\nrule {}: {}{}{}", ruleId(c.id, r.name),
                           toString(r.status), r.message.empty() ? "" : ": ", firstLine(r.message));
    for (const QualityRegression& q : c.regressions)
        fmt::format_to(std::back_inserter(out), "\nquality regression {}: {}",
                       q.rule.empty() ? c.id : ruleId(c.id, q.rule), q.describe());
    return out;
}

// What a reader of the dashboard must do about an unexpected pass: the baseline is kept true,
// so the line that lists the case has to go.
std::string unexpectedPassMessage(const CaseResult& c) {
    return fmt::format("{} passed, but the baseline lists it{}: remove that line from the baseline",
                       c.id, c.baseline.empty() ? "" : " as " + c.baseline);
}

void appendTestcase(std::string& out, const CaseResult& c) {
    fmt::format_to(std::back_inserter(out),
                   "    <testcase classname=\"glassay.{}{}\" name=\"{}\" time=\"{}\"",
                   c.api == "gl" ? "" : escapeXmlAttribute(c.api) + ".",
                   escapeXmlAttribute(c.feature), escapeXmlAttribute(c.id), seconds(c.duration_s));
    // An empty message would leave a dashboard with nothing to show; the status is the next best.
    const std::string message = c.message.empty() ? std::string(toString(c.status)) : c.message;
    // The gate's sentence says why this testcase passes or fails; absent for a plain run.
    const std::string gate = c.gate.empty() ? "" : "\ngate: " + c.gate;
    if (c.status == Status::UnexpectedPass) {
        const std::string headline = unexpectedPassMessage(c);
        fmt::format_to(
            std::back_inserter(out),
            ">\n      <failure type=\"{}\" message=\"{}\">{}</failure>\n"
            "    </testcase>\n",
            toString(c.status), escapeXmlAttribute(headline),
            escapeXmlText(headline + gate + "\n" + message + ruleLines(c) + attemptLines(c)));
    } else if (isFailure(c.status)) {
        const std::string details = gate + ruleLines(c) + attemptLines(c);
        fmt::format_to(
            std::back_inserter(out),
            ">\n      <failure type=\"{}\" message=\"{}\">{}</failure>\n    </testcase>\n",
            toString(c.status), escapeXmlAttribute(message), escapeXmlText(message + details));
    } else if (c.status == Status::Skip) {
        fmt::format_to(std::back_inserter(out),
                       ">\n      <skipped message=\"{}\"/>\n    </testcase>\n",
                       escapeXmlAttribute(message));
    } else if (c.status == Status::Warn || isGateStatus(c.status)) {
        // expected_fail, known_flake and flake pass: the gate accepted them, and says why.
        const std::string why = isGateStatus(c.status) ? "\ngate: " + gateSentence(c) : gate;
        const std::string baseline = c.baseline.empty() ? "" : "\nbaseline: " + c.baseline;
        fmt::format_to(std::back_inserter(out),
                       ">\n      <system-out>{}: {}</system-out>\n    </testcase>\n",
                       toString(c.status),
                       escapeXmlText(message + why + baseline + ruleLines(c) + attemptLines(c)));
    } else {
        out += "/>\n";
    }
}

}  // namespace

std::string renderJunit(const RunResults& r) {
    const std::map<Status, int> counts = r.summary();
    int failures = 0;  // the gate's failures: unexpected_pass is one too
    for (const auto& [status, count] : counts)
        if (isFailure(status)) failures += count;
    const auto tests = r.cases.size();
    const int skipped = counts.at(Status::Skip);
    const std::string time = seconds(r.environment.duration_s);

    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    fmt::format_to(std::back_inserter(out),
                   "<testsuites name=\"glassay\" tests=\"{}\" failures=\"{}\" errors=\"0\" "
                   "skipped=\"{}\" time=\"{}\">\n",
                   tests, failures, skipped, time);
    fmt::format_to(std::back_inserter(out),
                   "  <testsuite name=\"glassay\" tests=\"{}\" failures=\"{}\" errors=\"0\" "
                   "skipped=\"{}\" time=\"{}\" hostname=\"{}\">\n",
                   tests, failures, skipped, time, escapeXmlAttribute(r.environment.host));
    appendProperties(out, r.environment);
    for (const CaseResult& c : r.cases) appendTestcase(out, c);
    out += "  </testsuite>\n</testsuites>\n";
    return out;
}

void writeJunit(const std::filesystem::path& dir, const RunResults& r) {
    writeFileAtomically(dir / "junit.xml", renderJunit(r));
}

}  // namespace glassay::reports
