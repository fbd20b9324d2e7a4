#pragma once
// The run's results as data: what results.json holds (schema glassay.results.v1).
// Pure C++: nothing here knows about GL.
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/figures.hpp"
#include "reports/rules.hpp"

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
    // The API of its context: "gl" (desktop, compatibility profile; results.json files from
    // before there were others lack the field), "gles1", "gles3", "glcore" or any other name
    // (reports/ treats them all alike). Also the id's prefix, except for gl.
    std::string api = "gl";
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
    // artifact name -> what its image shows where the name alone does not say, e.g. "expected" ->
    // "middle of the allowed interval per pixel"; index.html puts it under the image.
    std::map<std::string, std::string> captions;
    // The gate's view: the baseline line this case matched ("Fail", "Crash", ... at file:line;
    // empty when none), every attempt in order, and why it does or does not fail the gate.
    std::string baseline;
    std::vector<Attempt> attempts;
    std::string gate;
    // The independent rules the case checks, each with its own outcome (reports/rules.hpp); empty
    // for a case that checks one. The case's own status is never better than its worst rule's.
    std::vector<RuleResult> rules;
    // metric name -> its direction and noise band, for the metrics that measure quality.
    std::map<std::string, QualityMetric> quality;
    // Set by a gate run against an earlier run (`run --against`): the quality metrics that got
    // worse than there by more than their band.
    std::vector<QualityRegression> regressions;
};

// What the case itself did, before a gate read it against a baseline, flakes or retries: its
// first attempt's status (a result without attempts had no gate).
Status ownOutcome(const CaseResult& c);

// The quality metrics `now` declares that are worse than in `old` beyond their band.
std::vector<QualityRegression> qualityRegressions(const CaseResult& old, const CaseResult& now);
const RuleResult* findRule(const CaseResult& c, std::string_view name);

struct Environment {
    // The API the fields below describe: the first of the run's APIs that had a context.
    std::string api = "gl";
    std::string backend;
    std::string gl_vendor, gl_renderer, gl_version, glsl_version;
    std::vector<std::string> extensions;
    nlohmann::json limits = nlohmann::json::object();  // name -> number or array of numbers
    std::string host;
    std::string glassay_version;
    std::string started;  // ISO 8601, UTC
    double duration_s = 0;
    // Each API the run asked for: its context's description under the keys above (with "api"),
    // or {"api", "available": false, "reason"} where the backend made none.
    nlohmann::json apis = nlohmann::json::array();
    // A merged report: the environment of every shard it was merged from.
    nlohmann::json shards = nlohmann::json::array();
};

// Where a field of Environment comes from.
enum class FieldOrigin {
    Backend,  // the backend the workers opened
    Driver,   // the GL implementation's own answers (strings, extensions, limits)
    Run,      // where, when and by which glassay the run happened; a merged run's shards
};

// What the writers and readers of Environment need to know about one of its fields.
struct EnvironmentField {
    // Its name in results.json, in the probe worker's description of its context (for Backend
    // and Driver fields), among junit.xml's properties and in compare's differences.
    std::string_view key;
    std::string_view label;  // its name among index.html's facts; empty: it has its own section
    FieldOrigin origin;
    // Compared between two runs; host, started and duration differ between any two runs.
    bool comparable = false;
    bool optional = false;  // results.json files written before the field existed lack it
    nlohmann::json::value_t shape = nlohmann::json::value_t::null;  // a JSON field's type
};

namespace detail {
template <class Visit, class... Env>
void visitEnvironments(Visit&& visit, Env&... e) {
    using enum FieldOrigin;
    using Shape = nlohmann::json::value_t;
    visit(EnvironmentField{"api", "API", Driver, true, true}, e.api...);
    visit(EnvironmentField{"backend", "Backend", Backend, true}, e.backend...);
    visit(EnvironmentField{"gl_vendor", "Vendor", Driver, true}, e.gl_vendor...);
    visit(EnvironmentField{"gl_renderer", "Renderer", Driver, true}, e.gl_renderer...);
    visit(EnvironmentField{"gl_version", "GL version", Driver, true}, e.gl_version...);
    visit(EnvironmentField{"glsl_version", "GLSL version", Driver, true}, e.glsl_version...);
    visit(EnvironmentField{"extensions", "", Driver, true}, e.extensions...);
    visit(EnvironmentField{"limits", "", Driver, true, false, Shape::object}, e.limits...);
    visit(EnvironmentField{"host", "Host", Run}, e.host...);
    visit(EnvironmentField{"glassay_version", "glassay version", Run, true}, e.glassay_version...);
    visit(EnvironmentField{"started", "Started", Run}, e.started...);
    visit(EnvironmentField{"duration_s", "Duration", Run}, e.duration_s...);
    visit(EnvironmentField{"shards", "", Run, false, true, Shape::array}, e.shards...);
    visit(EnvironmentField{"apis", "", Driver, true, true, Shape::array}, e.apis...);
}
}  // namespace detail

template <class Env>
concept AnEnvironment = std::is_same_v<std::remove_const_t<Env>, Environment>;

// Calls visit(field, member) for every member of `e` (an Environment, const or not), in the
// order of the struct. detail::visitEnvironments is the one list of Environment's fields that
// results.json, index.html, junit.xml, compare and the runner read: a new member is added there
// too, and each of them picks it up by its type (std::string, std::vector<std::string>,
// nlohmann::json or double).
template <AnEnvironment Env, class Visit>
void forEachField(Env& e, Visit&& visit) {
    detail::visitEnvironments(visit, e);
}

// Calls visit(field, member of a, the same member of b): two runs' environments side by side.
template <AnEnvironment EnvA, AnEnvironment EnvB, class Visit>
void forEachField(EnvA& a, EnvB& b, Visit&& visit) {
    detail::visitEnvironments(visit, a, b);
}

// Environment::apis by API name: "gles1" -> its entry. Entries without a string "api" (a
// hand-edited file) are left out; where a name repeats, the first entry counts.
std::map<std::string, nlohmann::json> contextsByApi(const nlohmann::json& apis);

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
