#pragma once
// `glassay merge DIR... --out DIR`: shard outputs combined as if one machine had run everything.
#include <filesystem>
#include <string>
#include <vector>

#include "harness/registry.hpp"

namespace glassay::gate {

struct MergeOptions {
    std::vector<std::filesystem::path> inputs;  // report directories or their results.json
    std::filesystem::path out;
    bool allowMixed = false;  // accept shards whose renderer, version or glassay differ
};

// Writes out/results.json, index.html, junit.xml, failures.txt and the shards' artifacts. Every
// input is read and checked before anything is written. Returns 1 when the merged run fails the
// gate, 0 otherwise; throws InputError or reports::ResultsError for bad input.
int mergeRuns(const MergeOptions& o, const Registry& registry);

}  // namespace glassay::gate
