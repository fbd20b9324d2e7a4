#pragma once
#include <string>
#include <vector>

namespace glassay::cli {

// `glassay matrix [NAME=]DIR... --out OUT`: several runs side by side. Each DIR is a report
// directory (or its results.json), optionally named for its column; the columns keep the order
// given, which is what "fixed between A and B" reads. Writes OUT/index.html and OUT/matrix.json
// and prints the page's first sentence. Returns 0; throws reports::ResultsError or
// std::invalid_argument (exit 2) for unreadable runs, repeated names or an OUT that is a run.
int matrixCommand(const std::vector<std::string>& runs, const std::string& outDir);

}  // namespace glassay::cli
