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

namespace glassay::reports {

inline constexpr std::string_view kResultsSchema = "glassay.results.v1";

enum class Status { Pass, Fail, Warn, Skip, Crash, Timeout };

// Every status in report order (worst first is not implied; see isFailure).
inline constexpr Status kAllStatuses[] = {Status::Pass, Status::Fail,  Status::Warn,
                                          Status::Skip, Status::Crash, Status::Timeout};

std::string_view toString(Status s);  // "pass", "fail", "warn", "skip", "crash", "timeout"
std::optional<Status> statusFromString(std::string_view s);
// fail, crash and timeout make `glassay run` exit 1.
bool isFailure(Status s);

struct Timing {
    double setup_s = 0, render_s = 0, readback_s = 0, reference_s = 0, analysis_s = 0;
};

struct CaseResult {
    std::string id;
    std::string feature;
    std::string description;
    Status status = Status::Fail;
    std::string message;
    double duration_s = 0;
    Timing timing;
    std::map<std::string, double> metrics;
    // Choices the spec leaves to the implementation, reported as information (never a verdict).
    std::map<std::string, std::string> info;
    // name -> path relative to the report directory, e.g. "cases/<id>/actual.png".
    std::map<std::string, std::string> artifacts;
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
};

struct RunResults {
    Environment environment;
    std::vector<CaseResult> cases;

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
