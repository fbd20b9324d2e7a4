// Reading the runs of a matrix and naming their columns. A run written by another glassay (an
// older or newer results schema) is still a column: where the strict reader refuses it, only the
// fields the matrix shows are read, leniently, and the column says so.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include "reports/escape.hpp"
#include "reports/html_parts.hpp"
#include "reports/matrix_model.hpp"

namespace glassay::reports {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json parseFile(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw ResultsError(fmt::format("{}: cannot open: {}", file.string(),
                                       std::generic_category().message(errno)));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    try {
        return json::parse(buffer.str());
    } catch (const json::parse_error& e) {
        std::string what = e.what();
        if (const auto end = what.find("] "); what.starts_with("[json.") && end != what.npos)
            what.erase(0, end + 2);
        throw ResultsError(fmt::format("{}: not valid JSON: {}", file.string(), what));
    }
}

std::string stringOr(const json& object, std::string_view key, std::string fallback = "") {
    if (!object.is_object()) return fallback;
    const auto it = object.find(key);
    return it != object.end() && it->is_string() ? it->get<std::string>() : fallback;
}

MatrixCase fromCaseResult(const CaseResult& c) {
    return {c.id,     c.api,       c.feature, c.message, std::string(toString(c.status)),
            c.status, c.artifacts, ""};
}

// Only what the matrix shows; entries without a string id are left out.
std::vector<MatrixCase> casesLeniently(const json& cases) {
    std::vector<MatrixCase> out;
    for (const json& j : cases) {
        if (!j.is_object() || !j.contains("id") || !j["id"].is_string()) continue;
        MatrixCase c;
        c.id = j["id"].get<std::string>();
        c.api = stringOr(j, "api", "gl");
        c.feature = stringOr(j, "feature");
        c.message = stringOr(j, "message");
        c.statusText = stringOr(j, "status", "unknown");
        c.status = statusFromString(c.statusText);
        if (const auto it = j.find("artifacts"); it != j.end() && it->is_object())
            for (const auto& [name, path] : it->items())
                if (path.is_string()) c.artifacts[name] = path.get<std::string>();
        out.push_back(std::move(c));
    }
    return out;
}

// The anchors index.html gives its cases: their position in the report's order.
void assignAnchors(MatrixRun& run) {
    const RunResults r = asRunResults(run);
    std::map<std::string, std::string> anchors;
    const std::vector<const CaseResult*> ordered = html::casesInReportOrder(r);
    for (std::size_t i = 0; i < ordered.size(); ++i)
        anchors.emplace(ordered[i]->id, html::caseAnchor(i));
    for (MatrixCase& c : run.cases)
        if (const auto it = anchors.find(c.id); it != anchors.end()) c.anchor = it->second;
}

std::string trimmed(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return std::string(s);
}

// The directory a run's column falls back to: "25-zink-egl" for /work/runs/25-zink-egl/.
std::string dirName(const fs::path& dir) {
    fs::path p = dir.lexically_normal();
    if (!p.has_filename()) p = p.parent_path();
    const std::string name = p.filename().string();
    return name.empty() || name == "." ? fs::absolute(dir).lexically_normal().filename().string()
                                       : name;
}

}  // namespace

RunResults asRunResults(const MatrixRun& run) {
    RunResults r;
    r.environment.gl_renderer = run.renderer;
    r.environment.backend = run.backend;
    for (const MatrixCase& c : run.cases) {
        // A status from a newer glassay is no verdict this one can count: left out.
        if (!c.status) continue;
        CaseResult cr;
        cr.id = c.id, cr.api = c.api, cr.feature = c.feature, cr.status = *c.status;
        r.cases.push_back(std::move(cr));
    }
    return r;
}

MatrixRun loadMatrixRun(const fs::path& dirOrFile) {
    std::error_code ec;
    const bool isDir = fs::is_directory(dirOrFile, ec);
    const fs::path file = isDir ? dirOrFile / "results.json" : dirOrFile;
    if (!fs::is_regular_file(file, ec))
        throw ResultsError(fmt::format("{}: no results.json (not a glassay report directory)",
                                       dirOrFile.string()));
    MatrixRun run;
    run.dir = isDir ? dirOrFile : (file.has_parent_path() ? file.parent_path() : ".");
    const json j = parseFile(file);
    if (!j.is_object() || !j.contains("cases") || !j["cases"].is_array())
        throw ResultsError(
            fmt::format("{}: not a glassay results file (no list of cases)", file.string()));
    run.schema = stringOr(j, "schema", "none");
    try {
        const RunResults r = resultsFromJson(j);
        for (const CaseResult& c : r.cases) run.cases.push_back(fromCaseResult(c));
    } catch (const std::exception& e) {  // ResultsError; a nlohmann type error all the same
        run.partial = quoteForMessage(e.what(), 160);
        run.cases = casesLeniently(j["cases"]);
    }
    const json environment = j.value("environment", json::object());
    run.renderer = stringOr(environment, "gl_renderer");
    run.glVersion = stringOr(environment, "gl_version");
    run.backend = stringOr(environment, "backend");
    run.glassayVersion = stringOr(environment, "glassay_version");
    assignAnchors(run);
    return run;
}

std::string driverName(std::string_view renderer) {
    const std::string head = trimmed(renderer.substr(0, renderer.find('(')));
    if (!head.empty() && std::islower(static_cast<unsigned char>(head.front())))
        return head.substr(0, head.find(' '));
    return head;
}

std::string mesaVersion(std::string_view glVersion) {
    const auto at = glVersion.find("Mesa ");
    if (at == std::string_view::npos) return "";
    std::string_view rest = glVersion.substr(at + 5);
    std::size_t n = 0;
    while (n < rest.size() && (std::isdigit(static_cast<unsigned char>(rest[n])) || rest[n] == '.'))
        ++n;
    std::string version(rest.substr(0, n));
    if (version.empty()) return "";
    // A development or release-candidate build is worth telling apart; a packaging suffix
    // ("-2~bpo12+1") is not.
    for (const std::string_view tag : {"-devel", "-rc"}) {
        if (rest.substr(n).starts_with(tag)) {
            std::size_t end = n + tag.size();
            while (end < rest.size() && std::isdigit(static_cast<unsigned char>(rest[end]))) ++end;
            version += rest.substr(n, end - n);
        }
    }
    return version;
}

std::string defaultColumnName(const MatrixRun& run) {
    std::string name;
    for (const std::string& part :
         {quoteForMessage(driverName(run.renderer), 40), mesaVersion(run.glVersion), run.backend})
        if (!part.empty()) name += (name.empty() ? "" : " ") + part;
    return name.empty() ? dirName(run.dir) : name;
}

void nameColumns(std::vector<MatrixRun>& runs, const std::vector<std::string>& names) {
    std::set<std::string> given;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        if (i >= names.size() || names[i].empty()) continue;
        if (!given.insert(names[i]).second)
            throw std::invalid_argument(fmt::format(
                "two runs are named '{}': give each a name of its own", quoteForMessage(names[i])));
    }
    std::vector<std::string> defaults(runs.size());
    std::map<std::string, int> uses;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const bool named = i < names.size() && !names[i].empty();
        defaults[i] = named ? names[i] : defaultColumnName(runs[i]);
        ++uses[defaults[i]];
    }
    std::set<std::string> taken;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const bool named = i < names.size() && !names[i].empty();
        std::string name = defaults[i];
        if (!named && uses[name] > 1) name = dirName(runs[i].dir);
        const std::string base = name;
        for (int n = 2; taken.count(name) > 0 || (!named && given.count(name) > 0); ++n)
            name = fmt::format("{} ({})", base, n);
        taken.insert(name);
        runs[i].name = name;
    }
}

}  // namespace glassay::reports
