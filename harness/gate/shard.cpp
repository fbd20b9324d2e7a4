#include "harness/gate/shard.hpp"

#include <cstdio>
#include <cstdlib>

#include "harness/gate/lists.hpp"

namespace glassay::gate {

Shard parseShard(const std::string& text, const std::string& what) {
    int k = 0, n = 0;
    char slash = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &k, &slash, &n, &extra) != 3 || slash != '/' ||
        n < 1 || k < 1 || k > n)
        throw InputError(what + " '" + text + "': expected K/N with 1 <= K <= N");
    return {k, n};
}

std::optional<Shard> chooseShard(const std::string& option) {
    if (!option.empty()) return parseShard(option, "--shard");
    const char* index = std::getenv("CI_NODE_INDEX");
    const char* total = std::getenv("CI_NODE_TOTAL");
    if (!index || !total || !*index || !*total) return std::nullopt;
    return parseShard(std::string(index) + "/" + total, "CI_NODE_INDEX/CI_NODE_TOTAL");
}

}  // namespace glassay::gate
