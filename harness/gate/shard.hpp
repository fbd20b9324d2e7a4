#pragma once
// --shard K/N: a deterministic 1/N of the selected cases, interleaved (case i goes to shard
// i mod N + 1) so that slow families spread across shards.
#include <optional>
#include <string>
#include <vector>

namespace glassay::gate {

struct Shard {
    int index = 1, total = 1;  // 1-based, as GitLab's CI_NODE_INDEX
    std::string text() const { return std::to_string(index) + "/" + std::to_string(total); }
    template <typename T>
    std::vector<T> pick(const std::vector<T>& all) const {
        std::vector<T> out;
        for (std::size_t i = 0; i < all.size(); ++i)
            if (static_cast<int>(i % total) == index - 1) out.push_back(all[i]);
        return out;
    }
};

// "2/5" -> {2, 5}; throws InputError (from lists.hpp) naming `what` for anything else.
Shard parseShard(const std::string& text, const std::string& what);

// --shard when given, else CI_NODE_INDEX/CI_NODE_TOTAL when both are set, else none.
std::optional<Shard> chooseShard(const std::string& option);

}  // namespace glassay::gate
