// matrix.json: what the matrix page shows, for scripts (schema glassay.matrix.v1). Links are
// relative to the directory matrix.json is in, like the page's; null where the file is missing.
#include <fmt/format.h>

#include "reports/escape.hpp"
#include "reports/html_parts.hpp"
#include "reports/matrix_model.hpp"

namespace glassay::reports {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json linkOrNull(const std::string& link) {
    return link.empty() ? json(nullptr) : json(link);
}

// Where the run is, from outDir.
std::string relativeDir(const fs::path& dir, const fs::path& outDir) {
    std::error_code ec;
    const fs::path relative = fs::relative(fs::absolute(dir), fs::absolute(outDir), ec);
    return ec ? fs::absolute(dir).generic_string() : relative.generic_string();
}

json runToJson(const MatrixRun& run, const std::string& note, const fs::path& outDir) {
    const RunResults r = asRunResults(run);
    json summary = json::object();
    for (const auto& [status, count] : r.summary()) summary[std::string(toString(status))] = count;
    // Features by API, as the page's table per run: api -> feature -> status -> count.
    json features = json::object();
    for (const CaseResult& c : r.cases) {
        json& counts = features[toValidUtf8(c.api)][toValidUtf8(c.feature)];
        const std::string status(toString(c.status));
        counts[status] = counts.contains(status) ? counts[status].get<int>() + 1 : 1;
    }
    return {{"name", toValidUtf8(run.name)},
            {"dir", toValidUtf8(relativeDir(run.dir, outDir))},
            {"report", linkOrNull(runLink(run, outDir, "index.html"))},
            {"renderer", toValidUtf8(run.renderer)},
            {"gl_version", toValidUtf8(run.glVersion)},
            {"backend", toValidUtf8(run.backend)},
            {"driver", toValidUtf8(driverName(run.renderer))},
            {"mesa_version", mesaVersion(run.glVersion)},
            {"glassay_version", toValidUtf8(run.glassayVersion)},
            {"results_schema", toValidUtf8(run.schema)},
            {"read", run.partial.empty() ? "full" : "partial"},
            {"partial_reason", toValidUtf8(run.partial)},
            {"note", toValidUtf8(note)},
            {"cases", run.cases.size()},
            {"summary", std::move(summary)},
            {"features", std::move(features)}};
}

json cellToJson(const MatrixRun& run, const MatrixCase* c, const fs::path& outDir) {
    if (!c) return nullptr;  // not run
    json artifacts = json::object();
    for (const auto& [name, relative] : c->artifacts)
        artifacts[toValidUtf8(name)] = linkOrNull(runLink(run, outDir, relative));
    return {{"status", toValidUtf8(c->statusText)},
            {"message", toValidUtf8(c->message)},
            {"link", linkOrNull(caseLink(run, *c, outDir))},
            {"artifacts", std::move(artifacts)}};
}

json differenceToJson(const MatrixRow& row, const std::vector<std::string>& names) {
    static constexpr const char* kKinds[] = {
        "regressed", "fails_only_on", "differs", "only_on", "passes_only_on", "fixed", "coverage"};
    const Difference& d = *row.difference;
    json runs = json::array(), statuses = json::array();
    for (const std::size_t r : d.runs) runs.push_back(toValidUtf8(names[r]));
    for (const MatrixCase* c : row.cells)
        statuses.push_back(c ? json(toValidUtf8(c->statusText)) : json(nullptr));
    return {{"id", toValidUtf8(row.id)},
            {"feature", toValidUtf8(row.feature)},
            {"api", toValidUtf8(row.api)},
            {"kind", kKinds[static_cast<int>(d.kind)]},
            {"text", toValidUtf8(differenceText(d, names))},
            {"runs", std::move(runs)},
            {"statuses", std::move(statuses)}};
}

}  // namespace

std::string runLink(const MatrixRun& run, const fs::path& outDir, std::string_view fileInRun) {
    std::error_code ec;
    const fs::path target = run.dir / fs::path(fileInRun);
    if (!fs::is_regular_file(target, ec)) return "";
    const fs::path relative = fs::relative(fs::absolute(target), fs::absolute(outDir), ec);
    return ec || relative.empty() ? "" : encodeUrlPath(relative.generic_string());
}

std::string caseLink(const MatrixRun& run, const MatrixCase& c, const fs::path& outDir) {
    const std::string page = runLink(run, outDir, "index.html");
    if (page.empty() || c.anchor.empty()) return page;
    return page + "#" + encodeUrlPath(c.anchor);
}

json matrixToJson(const Matrix& m, const fs::path& outDir) {
    std::vector<std::string> names;
    json runs = json::array();
    for (std::size_t i = 0; i < m.runs.size(); ++i) {
        names.push_back(m.runs[i].name);
        runs.push_back(runToJson(m.runs[i], m.columnNotes[i], outDir));
    }
    json differences = json::array(), coverage = json::array(), cases = json::array();
    for (const std::size_t i : m.differences)
        differences.push_back(differenceToJson(m.rows[i], names));
    for (const std::size_t i : m.coverage) coverage.push_back(differenceToJson(m.rows[i], names));
    for (const MatrixRow& row : m.rows) {
        json cells = json::array();
        for (std::size_t r = 0; r < m.runs.size(); ++r)
            cells.push_back(cellToJson(m.runs[r], row.cells[r], outDir));
        cases.push_back({{"id", toValidUtf8(row.id)},
                         {"feature", toValidUtf8(row.feature)},
                         {"api", toValidUtf8(row.api)},
                         {"cells", std::move(cells)}});
    }
    return {{"schema", kMatrixSchema},         {"headline", toValidUtf8(m.headline)},
            {"runs", std::move(runs)},         {"differences", std::move(differences)},
            {"coverage", std::move(coverage)}, {"cases", std::move(cases)}};
}

}  // namespace glassay::reports
