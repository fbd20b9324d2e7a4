#pragma once
// The run's results as data: what results.json holds (schema glassay.results.v1).
// Pure C++: nothing here knows about GL.
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/figures.hpp"

namespace glassay::reports {

inline constexpr std::string_view kResultsSchema = "glassay.results.v1";

// The last four come from the gate (baseline, flakes list, retries), never from a case itself.
enum class Status {
    Pass,
    Fail,
    Warn,
    Skip,
    Crash,
    Timeout,
    ExpectedFail,
    UnexpectedPass,
    KnownFlake,
    Flake
};

// Every status in report order (worst first is not implied; see isFailure).
inline constexpr Status kAllStatuses[] = {
    Status::Pass,       Status::Fail,    Status::Warn,         Status::Skip,
    Status::Crash,      Status::Timeout, Status::ExpectedFail, Status::UnexpectedPass,
    Status::KnownFlake, Status::Flake};

// "pass", "fail", "warn", "skip", "crash", "timeout", "expected_fail", "unexpected_pass",
// "known_flake", "flake"
std::string_view toString(Status s);
std::optional<Status> statusFromString(std::string_view s);
// fail, crash, timeout and unexpected_pass make `glassay run` exit 1.
bool isFailure(Status s);

// A metric that is a duration: its name ends in "_s" or "_ms" (e.g. "aniso16_render_ms").
bool isTimeMetric(std::string_view name);

struct Timing {
    double setup_s = 0, render_s = 0, readback_s = 0, reference_s = 0, analysis_s = 0;
    double artifacts_s = 0;  // encoding and writing the case's images (PNG, EXR)
};

// One run of a case in a worker process; a case retried after an unexpected failure has several.
struct Attempt {
    Status status = Status::Fail;
    std::string message;
    double duration_s = 0;
};

struct CaseResult {
    std::string id;
    std::string feature;
    std::string description;
    Status status = Status::Fail;
    std::string message;
    double duration_s = 0;
    Timing timing;
    // Deterministic measurements, except those named as times (isTimeMetric): they vary from
    // run to run like `timing` does, and comparisons leave them out.
    std::map<std::string, double> metrics;
    // Choices the spec leaves to the implementation, reported as information (never a verdict).
    std::map<std::string, std::string> info;
    // Informational figures (never a verdict): plots drawn as SVG, tables shown as they are.
    std::vector<Plot> plots;
    std::vector<Table> tables;
    // name -> path relative to the report directory, e.g. "cases/<id>/actual.png".
    std::map<std::string, std::string> artifacts;
    // The gate's view: the baseline line this case matched ("Fail", "Crash", ... at file:line;
    // empty when none), every attempt in order, and why it does or does not fail the gate.
    std::string baseline;
    std::vector<Attempt> attempts;
    std::string gate;
};

struct Environment {
    std::string backend;
    std::string gl_vendor, gl_renderer, gl_version, glsl_version;
    std::vector<std::string> extensions;
    nlohmann::json limits = nlohmann::json::object();  // name -> number or array of numbers
    std::string host;
    std::string glassay_version;
    std::string started;  // ISO 8601, UTC
    double duration_s = 0;
    // A merged report: the environment of every shard it was merged from.
    nlohmann::json shards = nlohmann::json::array();
};

struct RunResults {
    Environment environment;
    std::vector<CaseResult> cases;
    // How the gate was set up, when it was: {"baseline": path, "skips": path, "flakes": path,
    // "retries": n, "shard": "K/N", "stale": ["file:line id", ...]}; an empty object otherwise.
    nlohmann::json gate = nlohmann::json::object();
    // Which cases kept their images: "all", "failing" (every case that did not pass) or "none".
    std::string images = "all";

    std::map<Status, int> summary() const;  // every status present, zero where none
};

// Thrown for unreadable or malformed results; what() is one line naming the file and the problem.
struct ResultsError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

nlohmann::json toJson(const CaseResult& c);
CaseResult caseFromJson(const nlohmann::json& j);  // throws ResultsError
nlohmann::json toJson(const Environment& e);
Environment environmentFromJson(const nlohmann::json& j);  // throws ResultsError
nlohmann::json toJson(const RunResults& r);
RunResults resultsFromJson(const nlohmann::json& j);  // throws ResultsError

}  // namespace glassay::reports
