#pragma once
// The numbers `glassay bench` prints and writes to bench.json, computed from measured runs.
// Times are seconds summed over cases (core-seconds) unless they say wall.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/cli/bench_measure.hpp"

namespace glassay::cli {

// Where the time of a set of cases went, inside their workers.
struct Costs {
    int cases = 0;
    int files = 0;        // artifacts the cases wrote (PNG, EXR)
    double duration = 0;  // the cases' duration_s: everything below adds up to it
    // The cases' own phases (setup without the harness framebuffer, which is `fbo` below).
    double setup = 0, render = 0, readback = 0, reference = 0, analysis = 0;
    // Encoding and writing the PNG/EXR images (the Artifacts phase).
    double artifacts = 0;
    // Inside the body but outside every phase: unscoped work of the case.
    double unphased = 0;
    // The harness around the body: a fresh context, the framebuffer, destroying both, removing
    // old artifacts, and what is left (building the result).
    double context = 0, fbo = 0, teardown = 0, clean = 0, other = 0;
    // Reference results taken from the worker's memo (computed by an earlier case), and computed.
    int memo_hits = 0, memo_misses = 0;

    double gl() const { return render + readback; }
    double harness() const { return context + fbo + teardown + clean + other; }
};

// The runner's costs outside the workers' cases.
struct RunnerCosts {
    double probe = 0;           // the first worker: start, context, description
    int workers = 0;            // started besides the probe
    double worker_start = 0;    // theirs: launch to backend open, summed
    double worker_to_main = 0;  // of which: to the worker loop (exec, dynamic linking)
    double roundtrip = 0;       // request to parsed result, beyond the case's duration (IPC, JSON)
    double to_worker = 0;       // of which: the request waiting for the worker to read it
    double to_runner = 0;       // the answer waiting for the runner to parse it
    double results_json = 0;    // results.json rewritten after each case
    int results_json_writes = 0;
    double final_reports = 0;  // index.html, junit.xml, failures.txt
    // The PNG module (OpenImageIO), loaded once per process before the first run, outside every
    // run's wall time; 0 with --images none.
    double png_module = 0;
};

struct CaseRow {
    std::string id, status;
    double duration = 0, gl = 0;
    std::string top_other;  // the largest non-GL part ("reference", "artifacts", ...)
    double top_other_s = 0;
};

struct RunSummary {
    std::string label;
    int width = 0, height = 0, jobs = 0;
    double wall = 0;
    Costs total;
    std::map<std::string, Costs> families;  // by feature
    std::map<std::string, Costs> apis;      // by API: "gl", "gles1"
    std::map<std::string, Costs> groups;    // by [api.]feature.group
    RunnerCosts runner;
    double fixed_per_case = 0;     // process, context, FBO, bookkeeping, per case (core-seconds)
    double overhead_per_case = 0;  // (wall x jobs - sum of phases) / cases: idle cores included
    double worker_max_rss_mib = 0, runner_max_rss_mib = 0, children_max_rss_mib = 0;
    double load_before = 0, load_after = 0;
    std::vector<CaseRow> slowest;      // ten, by duration
    std::vector<CaseRow> most_non_gl;  // ten, by duration minus render and readback
    std::string spawn;
    std::string images;  // which cases kept their images (--images)
};

RunSummary summarize(const Measured& m);

// How time grows with pixels, jobs and the number of cases.
struct ScalingPoint {
    std::string label;
    int width = 0, height = 0, jobs = 0, cases = 0;
    double wall = 0;
    Costs total;
    std::map<std::string, Costs> families;
};
struct LineFit {
    double intercept = 0, slope = 0;  // wall = intercept + slope x cases
    double max_residual = 0;          // the largest |measured - fitted| / measured
};
struct Scaling {
    std::vector<ScalingPoint> grid;     // two sizes x jobs 1 and 2
    std::vector<ScalingPoint> subsets;  // interleaved quarter, half, all, jobs 1, first size
    LineFit cases_fit;
};

ScalingPoint scalingPoint(const Measured& m);
LineFit fitLine(const std::vector<ScalingPoint>& points);

nlohmann::json toJson(const RunSummary& s);
nlohmann::json toJson(const Scaling& s);

}  // namespace glassay::cli
