// `glassay compare`: reads both runs, prints the summary, writes the HTML page when asked. The
// comparison itself is pure (reports/compare.hpp); this file only deals with paths.
#include "harness/cli/compare_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include <fmt/format.h>

#include "reports/compare.hpp"
#include "reports/writers.hpp"

namespace glassay::cli {
namespace {

namespace fs = std::filesystem;

struct Run {
    reports::RunResults results;
    fs::path dir;  // the artifact paths in results.json are relative to it
};

Run readRun(const std::string& path) {
    const fs::path file = reports::resultsFileOf(path);
    Run run{reports::readResultsJson(file), file.parent_path()};
    if (run.dir.empty()) run.dir = ".";
    return run;
}

}  // namespace

int compareCommand(const std::string& oldPath, const std::string& newPath,
                   const std::optional<std::string>& outDir, double thresholdPercent) {
    if (!std::isfinite(thresholdPercent) || thresholdPercent < 0)
        throw std::invalid_argument(
            fmt::format("--threshold {}: expected a percentage of 0 or more", thresholdPercent));
    // Both are read before anything is written: bad input leaves no half-made page behind.
    const Run oldRun = readRun(oldPath);
    const Run newRun = readRun(newPath);
    const reports::Comparison comparison =
        reports::compareRuns(oldRun.results, newRun.results, thresholdPercent / 100);
    std::cout << reports::renderCompareText(comparison) << std::flush;
    if (outDir) {
        const fs::path dir = *outDir;
        fs::create_directories(dir);
        reports::writeCompareHtml(dir, comparison, oldRun.dir, newRun.dir);
        std::printf("glassay: compare report: %s\n", (dir / "index.html").c_str());
    }
    return reports::hasRegressions(comparison) ? 1 : 0;
}

}  // namespace glassay::cli
