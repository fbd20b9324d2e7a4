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

// One case in one or both runs, or one rule of a case ("<case>@<rule>", with the case's
// artifacts). A side the case or rule is absent from has no status and is empty.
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

// A quality metric of a case in both runs that got worse beyond its noise band (reports/rules.hpp).
struct QualityChange {
    std::string id;  // the row: "<case>@<rule>", or the case's id for the case as a whole
    QualityRegression regression;
};

struct Comparison {
    double threshold = 0.05;  // as given to compareRuns
    Environment oldEnvironment, newEnvironment;
    std::size_t oldCases = 0, newCases = 0, unchanged = 0;

    // Severity rose (fell): of a case, or of a rule of a case in both runs, as its own row
    // "<case>@<rule>" after its case's, even where the case's status stayed the same.
    std::vector<CaseChange> regressions;
    std::vector<CaseChange> fixes;
    // Same severity, another status: fail <-> expected_fail, pass <-> unexpected_pass, warn <->
    // flake; the gate's reading of the case changed, the driver's did not.
    std::vector<CaseChange> reclassified;
    std::vector<CaseChange> coverage;  // became skip or stopped being skip
    std::vector<CaseChange> added;     // only in the new run (a case, or a rule: see compareRuns)
    std::vector<CaseChange> removed;   // only in the old run
    // Quality metrics worse than before beyond their band; they make hasRegressions true.
    std::vector<QualityChange> quality;
    EnvironmentDiff environment;
    // Metrics that moved beyond the threshold (information), except those in `quality`.
    std::vector<MetricDrift> drifts;
};

// Cases are matched by id (the first one where a run repeats an id). Case lists follow the new
// run's order (removed cases the old run's). `threshold` is a fraction: 0.05 for 5 %.
//
// The rules of a case in both runs are matched by name and sorted like cases. A rule only one
// side has: where the other side's case passed (pass, unexpected_pass), the rule counts as a
// pass there, since a passing case passed every check it made; otherwise it is listed among the
// added (removed) rows, because which of that case's checks failed is not known. Neither where
// either side skipped the case (its coverage change says it).
//
// Quality metrics are judged by the new run's declarations (direction, band), or the old run's
// for a metric the new run declares none for.
Comparison compareRuns(const RunResults& oldRun, const RunResults& newRun, double threshold);
// A regression (of a case or a rule) or a quality regression: `glassay compare` exits 1.
bool hasRegressions(const Comparison& c);

// The quality regressions from `old` to `now`: qualityRegressions (results.hpp) with the
// declarations of `now`, and those of `old` for the metrics `now` declares none for.
std::vector<QualityRegression> qualityRegressionsBetween(const CaseResult& old,
                                                         const CaseResult& now);

// Whether a metric moved by more than `threshold` (see MetricDrift); the drift when it did.
std::optional<MetricDrift> metricDrift(const std::string& id, const std::string& metric,
                                       double oldValue, double newValue, double threshold);

// For stdout: a counts line first, then one line per change, for example
//   regression cubemap.faces.x: pass -> fail: face +X sampled where ...
//   quality regression aniso.q@level_16: rms_k16 8.4, was 0.47 (lower is better; noise band 1)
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
