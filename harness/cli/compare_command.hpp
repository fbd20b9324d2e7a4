#pragma once
#include <optional>
#include <string>

namespace glassay::cli {

// `glassay compare OLD NEW [--out DIR] [--threshold PERCENT]`: OLD and NEW are results.json
// files or the directories holding them. Prints the summary to stdout, writes DIR/index.html
// when --out is given. Returns 1 when NEW regresses against OLD, 0 otherwise; throws
// reports::ResultsError (exit 2) for unreadable input.
int compareCommand(const std::string& oldPath, const std::string& newPath,
                   const std::optional<std::string>& outDir, double thresholdPercent);

}  // namespace glassay::cli
