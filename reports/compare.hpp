#pragma once
// `glassay compare OLD NEW`: what changed between two runs. Pure: two RunResults in, a
// Comparison out; the renderers turn it into the stdout summary and an HTML page.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "reports/results.hpp"

namespace glassay::reports {

// How bad an outcome is, for telling a regression from a fix: pass and unexpected_pass 0 (the
// case passed), warn, flake and known_flake 1, fail and expected_fail 3 (a known failure is still
// a failure), timeout 4, crash 5. skip has no rank: it says nothing about the driver.
std::optional<int> severity(Status s);

// One case in one or both runs. A side the case is absent from has no status and is empty.
struct CaseChange {
    std::string id;
    std::optional<Status> oldStatus, newStatus;
    std::string oldMessage, newMessage;                             // first lines
    std::map<std::string, std::string> oldArtifacts, newArtifacts;  // relative to each run's dir
};

// An environment field that differs; `field` is the results.json name ("gl_renderer", ...), or
// "limits.NAME" for a limit, whose values are JSON text ("absent" where a run lacks it).
struct FieldChange {
    std::string field;
    std::string oldValue, newValue;
};

struct EnvironmentDiff {
    std::vector<FieldChange> fields;  // backend, vendor, renderer, versions, then limits
    std::vector<std::string> extensionsAdded, extensionsRemoved;  // sorted
    bool empty() const {
        return fields.empty() && extensionsAdded.empty() && extensionsRemoved.empty();
    }
    std::size_t size() const {
        return fields.size() + extensionsAdded.size() + extensionsRemoved.size();
    }
};

// A metric of a case in both runs that moved by more than the threshold. `change` is relative,
// (new - old) / |old|, except where old is 0 (`absolute`: new - old). A value that became or
// stopped being NaN or infinite always drifts, with change NaN: no ratio describes it.
struct MetricDrift {
    std::string id, metric;
    double oldValue = 0, newValue = 0;
    double change = 0;
    bool absolute = false;
};

struct Comparison {
    double threshold = 0.05;  // as given to compareRuns
    Environment oldEnvironment, newEnvironment;
    std::size_t oldCases = 0, newCases = 0, unchanged = 0;

    std::vector<CaseChange> regressions;  // severity rose
    std::vector<CaseChange> fixes;        // severity fell
    // Same severity, another status: fail <-> expected_fail, pass <-> unexpected_pass, warn <->
    // flake; the gate's reading of the case changed, the driver's did not.
    std::vector<CaseChange> reclassified;
    std::vector<CaseChange> coverage;  // became skip or stopped being skip
    std::vector<CaseChange> added;     // only in the new run
    std::vector<CaseChange> removed;   // only in the old run
    EnvironmentDiff environment;
    std::vector<MetricDrift> drifts;
};

// Cases are matched by id (the first one where a run repeats an id). Case lists follow the new
// run's order (removed cases the old run's). `threshold` is a fraction: 0.05 for 5 %.
Comparison compareRuns(const RunResults& oldRun, const RunResults& newRun, double threshold);
bool hasRegressions(const Comparison& c);

// Whether a metric moved by more than `threshold` (see MetricDrift); the drift when it did.
std::optional<MetricDrift> metricDrift(const std::string& id, const std::string& metric,
                                       double oldValue, double newValue, double threshold);

// For stdout: a counts line first, then one line per change, for example
//   regression cubemap.faces.x: pass -> fail: face +X sampled where ...
// Driver strings are made safe for a terminal (no control characters, valid UTF-8).
std::string renderCompareText(const Comparison& c);

// One self-contained page (like index.html) with before/after images side by side, embedded
// from the run directories the artifact paths are relative to.
std::string renderCompareHtml(const Comparison& c, const std::filesystem::path& oldDir,
                              const std::filesystem::path& newDir);
// outDir/index.html, replaced atomically; outDir must exist.
void writeCompareHtml(const std::filesystem::path& outDir, const Comparison& c,
                      const std::filesystem::path& oldDir, const std::filesystem::path& newDir);

}  // namespace glassay::reports
