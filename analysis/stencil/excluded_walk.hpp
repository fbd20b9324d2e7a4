#pragma once
// The pixel walk every stencil comparison shares: pixels the reference cannot decide (edges, depth
// ties) are counted and painted dark grey in the error map; the rest go to the comparison.
#include <cstddef>

#include "core/image.hpp"

namespace glassay::analysis::stencil {

// Row by row over `excluded`'s size, which the caller has checked is the compared images' size;
// `compare(x, y)` sees only the pixels `excluded` leaves at zero. Returns how many it left out.
template <class Compare>
std::size_t forEachIncluded(const core::Image8& excluded, core::Image8& errorMap, Compare&& compare) {
    std::size_t count = 0;
    for (int y = 0; y < excluded.height; ++y) {
        for (int x = 0; x < excluded.width; ++x) {
            if (excluded.at(x, y)) {
                ++count;
                for (int c = 0; c < 3; ++c) errorMap.at(x, y, c) = 64;
                continue;
            }
            compare(x, y);
        }
    }
    return count;
}

}  // namespace glassay::analysis::stencil
