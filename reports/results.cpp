// results.json <-> RunResults. Parsing is strict (every field of the schema must be present with
// its type) because the only producer is our own writer: anything else is a truncated or foreign
// file, and the error names the exact field so it can be found.
#include "reports/results.hpp"

#include <type_traits>

#include <fmt/format.h>

#include "reports/escape.hpp"
#include "reports/rules_json.hpp"
#include "reports/strict_json.hpp"

namespace glassay::reports {

using nlohmann::json;

std::string_view toString(Status s) {
    switch (s) {
        case Status::Pass:
            return "pass";
        case Status::Fail:
            return "fail";
        case Status::Warn:
            return "warn";
        case Status::Skip:
            return "skip";
        case Status::Crash:
            return "crash";
        case Status::Timeout:
            return "timeout";
        case Status::ExpectedFail:
            return "expected_fail";
        case Status::UnexpectedPass:
            return "unexpected_pass";
        case Status::KnownFlake:
            return "known_flake";
        case Status::Flake:
            return "flake";
    }
    return "unknown";
}

std::optional<Status> statusFromString(std::string_view s) {
    for (const Status status : kAllStatuses) {
        if (toString(status) == s) return status;
    }
    return std::nullopt;
}

bool isFailure(Status s) {
    return s == Status::Fail || s == Status::Crash || s == Status::Timeout ||
           s == Status::UnexpectedPass;
}

bool isTimeMetric(std::string_view name) {
    return name.ends_with("_s") || name.ends_with("_ms");
}

std::map<std::string, json> contextsByApi(const json& apis) {
    std::map<std::string, json> out;
    if (!apis.is_array()) return out;
    for (const json& e : apis)
        if (e.is_object() && e.contains("api") && e["api"].is_string())
            out.emplace(e["api"].get<std::string>(), e);
    return out;
}

Status ownOutcome(const CaseResult& c) {
    return c.attempts.empty() ? c.status : c.attempts.front().status;
}

std::map<Status, int> RunResults::summary() const {
    std::map<Status, int> counts;
    for (const Status status : kAllStatuses) counts[status] = 0;
    for (const CaseResult& c : cases) ++counts[c.status];
    return counts;
}

// ---- writing ----------------------------------------------------------------------------------

namespace {

using strict::finiteOrNull;

// Driver strings may be broken UTF-8, which nlohmann::json refuses to serialise.
json stringMapToJson(const std::map<std::string, std::string>& m) {
    json out = json::object();
    for (const auto& [key, value] : m) out[toValidUtf8(key)] = toValidUtf8(value);
    return out;
}

json plotsToJson(const std::vector<Plot>& plots) {
    json out = json::array();
    for (const Plot& p : plots) {
        json series = json::array();
        for (const Series& s : p.series) {
            json points = json::array();
            for (const auto& [x, y] : s.points)
                points.push_back({finiteOrNull(x), finiteOrNull(y)});
            series.push_back({{"name", toValidUtf8(s.name)}, {"points", std::move(points)}});
        }
        out.push_back({{"title", toValidUtf8(p.title)},
                       {"x_label", toValidUtf8(p.x_label)},
                       {"y_label", toValidUtf8(p.y_label)},
                       {"times", p.times},
                       {"series", std::move(series)}});
    }
    return out;
}

json tablesToJson(const std::vector<Table>& tables) {
    json out = json::array();
    for (const Table& t : tables) {
        json columns = json::array();
        for (const std::string& c : t.columns) columns.push_back(toValidUtf8(c));
        json rows = json::array();
        for (const auto& row : t.rows) {
            json cells = json::array();
            for (const std::string& cell : row) cells.push_back(toValidUtf8(cell));
            rows.push_back(std::move(cells));
        }
        out.push_back({{"title", toValidUtf8(t.title)},
                       {"columns", std::move(columns)},
                       {"rows", std::move(rows)}});
    }
    return out;
}

}  // namespace

json toJson(const CaseResult& c) {
    json metrics = json::object();
    for (const auto& [name, value] : c.metrics) metrics[toValidUtf8(name)] = finiteOrNull(value);
    json attempts = json::array();
    for (const Attempt& a : c.attempts)
        attempts.push_back({{"status", toString(a.status)},
                            {"message", toValidUtf8(a.message)},
                            {"duration_s", finiteOrNull(a.duration_s)}});
    json out = {
        {"id", toValidUtf8(c.id)},
        {"api", toValidUtf8(c.api)},
        {"feature", toValidUtf8(c.feature)},
        {"description", toValidUtf8(c.description)},
        {"status", toString(c.status)},
        {"message", toValidUtf8(c.message)},
        {"duration_s", finiteOrNull(c.duration_s)},
        {"timing",
         {{"setup_s", finiteOrNull(c.timing.setup_s)},
          {"render_s", finiteOrNull(c.timing.render_s)},
          {"readback_s", finiteOrNull(c.timing.readback_s)},
          {"reference_s", finiteOrNull(c.timing.reference_s)},
          {"analysis_s", finiteOrNull(c.timing.analysis_s)},
          {"artifacts_s", finiteOrNull(c.timing.artifacts_s)}}},
        {"metrics", std::move(metrics)},
        {"info", stringMapToJson(c.info)},
        {"plots", plotsToJson(c.plots)},
        {"tables", tablesToJson(c.tables)},
        {"artifacts", stringMapToJson(c.artifacts)},
        {"captions", stringMapToJson(c.captions)},
        {"baseline", toValidUtf8(c.baseline)},
        {"attempts", std::move(attempts)},
        {"gate", toValidUtf8(c.gate)},
    };
    addRuleFields(out, c);
    return out;
}

json toJson(const Environment& e) {
    json out = json::object();
    forEachField(e, [&](const EnvironmentField& f, const auto& value) {
        using Value = std::decay_t<decltype(value)>;
        json& j = out[std::string(f.key)];
        if constexpr (std::is_same_v<Value, std::string>) {
            j = toValidUtf8(value);
        } else if constexpr (std::is_same_v<Value, std::vector<std::string>>) {
            j = json::array();
            for (const std::string& item : value) j.push_back(toValidUtf8(item));
        } else if constexpr (std::is_same_v<Value, json>) {
            j = value.type() == f.shape ? value : json(f.shape);
        } else {
            j = finiteOrNull(value);
        }
    });
    return out;
}

json toJson(const RunResults& r) {
    json summary = json::object();
    for (const auto& [status, count] : r.summary()) summary[std::string(toString(status))] = count;
    json cases = json::array();
    for (const CaseResult& c : r.cases) cases.push_back(toJson(c));
    return {
        {"schema", kResultsSchema},        {"environment", toJson(r.environment)},
        {"summary", std::move(summary)},   {"gate", r.gate.is_object() ? r.gate : json::object()},
        {"images", toValidUtf8(r.images)}, {"cases", std::move(cases)},
    };
}

// ---- reading ----------------------------------------------------------------------------------

namespace {

using namespace strict;

std::vector<Plot> parsePlots(const json& j, const std::string& path) {
    std::vector<Plot> plots;
    const json& array = arrayField(j, "plots", path);
    for (std::size_t i = 0; i < array.size(); ++i) {
        const std::string p = index(join(path, "plots"), i);
        expectObject(array[i], p);
        Plot plot{stringField(array[i], "title", p),
                  stringField(array[i], "x_label", p),
                  stringField(array[i], "y_label", p),
                  {},
                  false};
        if (array[i].contains("times")) {
            const json& times = array[i]["times"];
            if (!times.is_boolean())
                fail(join(p, "times"),
                     fmt::format("expected a boolean, got {}", times.type_name()));
            plot.times = times.get<bool>();
        }
        const json& series = arrayField(array[i], "series", p);
        for (std::size_t k = 0; k < series.size(); ++k) {
            const std::string sp = index(join(p, "series"), k);
            expectObject(series[k], sp);
            Series s{stringField(series[k], "name", sp), {}};
            const json& points = arrayField(series[k], "points", sp);
            for (std::size_t n = 0; n < points.size(); ++n) {
                const std::string pp = index(join(sp, "points"), n);
                if (!points[n].is_array() || points[n].size() != 2)
                    fail(pp, "expected an [x, y] pair");
                s.points.emplace_back(readNumber(points[n][0], pp), readNumber(points[n][1], pp));
            }
            plot.series.push_back(std::move(s));
        }
        plots.push_back(std::move(plot));
    }
    return plots;
}

std::vector<Table> parseTables(const json& j, const std::string& path) {
    std::vector<Table> tables;
    const json& array = arrayField(j, "tables", path);
    for (std::size_t i = 0; i < array.size(); ++i) {
        const std::string p = index(join(path, "tables"), i);
        expectObject(array[i], p);
        Table t{stringField(array[i], "title", p), stringArrayField(array[i], "columns", p), {}};
        const json& rows = arrayField(array[i], "rows", p);
        for (std::size_t r = 0; r < rows.size(); ++r) {
            const std::string rp = index(join(p, "rows"), r);
            if (!rows[r].is_array()) fail(rp, "expected an array of strings");
            std::vector<std::string> cells;
            for (std::size_t k = 0; k < rows[r].size(); ++k)
                cells.push_back(readString(rows[r][k], index(rp, k)));
            t.rows.push_back(std::move(cells));
        }
        tables.push_back(std::move(t));
    }
    return tables;
}

CaseResult parseCase(const json& j, const std::string& path) {
    expectObject(j, path);
    CaseResult c;
    c.id = stringField(j, "id", path);
    // Added with the second API: older files are all desktop GL.
    if (j.contains("api")) c.api = stringField(j, "api", path);
    c.feature = stringField(j, "feature", path);
    c.description = stringField(j, "description", path);
    c.status = statusField(j, path);
    c.message = stringField(j, "message", path);
    c.duration_s = numberField(j, "duration_s", path);

    const json& timing = objectField(j, "timing", path);
    const std::string timingPath = join(path, "timing");
    c.timing.setup_s = numberField(timing, "setup_s", timingPath);
    c.timing.render_s = numberField(timing, "render_s", timingPath);
    c.timing.readback_s = numberField(timing, "readback_s", timingPath);
    c.timing.reference_s = numberField(timing, "reference_s", timingPath);
    c.timing.analysis_s = numberField(timing, "analysis_s", timingPath);
    // Added after the first reports: older results.json files lack it.
    if (timing.contains("artifacts_s"))
        c.timing.artifacts_s = numberField(timing, "artifacts_s", timingPath);

    const std::string metricsPath = join(path, "metrics");
    for (const auto& [name, value] : objectField(j, "metrics", path).items())
        c.metrics[name] = readNumber(value, join(metricsPath, quoteForMessage(name)));
    c.info = stringMapField(j, "info", path);
    c.artifacts = stringMapField(j, "artifacts", path);
    // Arrived with the expected images: older files have no captions.
    if (j.contains("captions")) c.captions = stringMapField(j, "captions", path);
    // Figures arrived after the first files were written: absent means "none".
    if (j.contains("plots")) c.plots = parsePlots(j, path);
    if (j.contains("tables")) c.tables = parseTables(j, path);
    // The gate's fields arrived after the first files were written: absent means "no gate".
    if (j.contains("baseline")) c.baseline = stringField(j, "baseline", path);
    if (j.contains("gate")) c.gate = stringField(j, "gate", path);
    if (j.contains("attempts")) {
        const json& attempts = member(j, "attempts", path);
        const std::string attemptsPath = join(path, "attempts");
        if (!attempts.is_array())
            fail(attemptsPath, fmt::format("expected an array, got {}", attempts.type_name()));
        for (std::size_t i = 0; i < attempts.size(); ++i) {
            const std::string p = index(attemptsPath, i);
            expectObject(attempts[i], p);
            Attempt a;
            a.status = statusField(attempts[i], p);
            a.message = stringField(attempts[i], "message", p);
            a.duration_s = numberField(attempts[i], "duration_s", p);
            c.attempts.push_back(std::move(a));
        }
    }
    readRuleFields(j, path, c);
    return c;
}

// A JSON field: limits must be an object; shards an array.
const json& jsonField(const json& j, const EnvironmentField& f, const std::string& path) {
    if (f.shape == json::value_t::object) return objectField(j, f.key, path);
    const json& value = member(j, f.key, path);
    if (value.type() != f.shape) fail(join(path, f.key), "expected an array");
    return value;
}

Environment parseEnvironment(const json& j, const std::string& path) {
    expectObject(j, path);
    Environment e;
    forEachField(e, [&](const EnvironmentField& f, auto& value) {
        using Value = std::decay_t<decltype(value)>;
        if (f.optional && !j.contains(f.key)) return;
        if constexpr (std::is_same_v<Value, std::string>)
            value = stringField(j, f.key, path);
        else if constexpr (std::is_same_v<Value, std::vector<std::string>>)
            value = stringArrayField(j, f.key, path);
        else if constexpr (std::is_same_v<Value, json>)
            value = jsonField(j, f, path);
        else
            value = numberField(j, f.key, path);
    });
    return e;
}

}  // namespace

CaseResult caseFromJson(const json& j) {
    return parseCase(j, "");
}

Environment environmentFromJson(const json& j) {
    return parseEnvironment(j, "");
}

RunResults resultsFromJson(const json& j) {
    expectObject(j, "");
    const std::string schema = stringField(j, "schema", "");
    if (schema != kResultsSchema)
        fail("schema",
             fmt::format("expected '{}', got '{}'", kResultsSchema, quoteForMessage(schema)));

    RunResults r;
    r.environment = parseEnvironment(member(j, "environment", ""), "environment");
    // The summary is derived from the cases, so its stored counts are not read back.
    objectField(j, "summary", "");
    if (j.contains("gate")) r.gate = objectField(j, "gate", "");
    if (j.contains("images")) {
        r.images = stringField(j, "images", "");
        if (r.images != "all" && r.images != "failing" && r.images != "none")
            fail("images", fmt::format("expected 'all', 'failing' or 'none', got '{}'",
                                       quoteForMessage(r.images)));
    }
    const json& cases = member(j, "cases", "");
    if (!cases.is_array())
        fail("cases", fmt::format("expected an array, got {}", cases.type_name()));
    for (std::size_t i = 0; i < cases.size(); ++i)
        r.cases.push_back(parseCase(cases[i], index("cases", i)));
    return r;
}

}  // namespace glassay::reports
