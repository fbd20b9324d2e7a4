#pragma once
// `glassay bench`'s tables as plain text.
#include <string>

#include "harness/cli/bench_summary.hpp"

namespace glassay::cli {

// `environment` is the run's results.json environment (renderer, version).
std::string benchText(const RunSummary& s, const reports::Environment& environment);
std::string scalingText(const Scaling& s);

}  // namespace glassay::cli
