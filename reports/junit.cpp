// junit.xml for CI dashboards: one <testsuite> named "glassay", one <testcase> per case.
// fail, crash and timeout are all <failure>s (type tells them apart); warn passes and carries its
// message in <system-out>; skip is <skipped>.
#include <cmath>

#include <fmt/format.h>

#include "reports/escape.hpp"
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

void appendProperties(std::string& out, const Environment& e) {
    out += "    <properties>\n";
    appendProperty(out, "backend", e.backend);
    appendProperty(out, "gl_vendor", e.gl_vendor);
    appendProperty(out, "gl_renderer", e.gl_renderer);
    appendProperty(out, "gl_version", e.gl_version);
    appendProperty(out, "glsl_version", e.glsl_version);
    appendProperty(out, "host", e.host);
    appendProperty(out, "glassay_version", e.glassay_version);
    appendProperty(out, "started", e.started);
    out += "    </properties>\n";
}

void appendTestcase(std::string& out, const CaseResult& c) {
    fmt::format_to(std::back_inserter(out),
                   "    <testcase classname=\"glassay.{}\" name=\"{}\" time=\"{}\"",
                   escapeXmlAttribute(c.feature), escapeXmlAttribute(c.id), seconds(c.duration_s));
    // An empty message would leave a dashboard with nothing to show; the status is the next best.
    const std::string message = c.message.empty() ? std::string(toString(c.status)) : c.message;
    if (isFailure(c.status)) {
        fmt::format_to(
            std::back_inserter(out),
            ">\n      <failure type=\"{}\" message=\"{}\">{}</failure>\n    </testcase>\n",
            toString(c.status), escapeXmlAttribute(message), escapeXmlText(message));
    } else if (c.status == Status::Skip) {
        fmt::format_to(std::back_inserter(out),
                       ">\n      <skipped message=\"{}\"/>\n    </testcase>\n",
                       escapeXmlAttribute(message));
    } else if (c.status == Status::Warn) {
        fmt::format_to(std::back_inserter(out),
                       ">\n      <system-out>warn: {}</system-out>\n    </testcase>\n",
                       escapeXmlText(message));
    } else {
        out += "/>\n";
    }
}

}  // namespace

std::string renderJunit(const RunResults& r) {
    const std::map<Status, int> counts = r.summary();
    const int failures =
        counts.at(Status::Fail) + counts.at(Status::Crash) + counts.at(Status::Timeout);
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
