#pragma once
// Comparison of an image against per-pixel, per-channel bounds: the values a conforming
// implementation may produce where the spec leaves freedom.
#include <cstddef>
#include <string>

#include "core/image.hpp"

namespace glassay::analysis::aniso {

struct Bounds {
    core::Image8 lo, hi;  // inclusive, same shape as the image they bound
    core::Image8 mask;    // one channel: 0 where the pixel is not judged
};

struct RangeDiff {
    std::size_t outside = 0, compared = 0;
    int firstX = -1, firstY = -1, firstChannel = 0;  // first offender, bottom row first
    int firstActual = 0, firstLo = 0, firstHi = 0;
    int worstExcess = 0;  // largest distance outside the bounds, in 8-bit units
    core::Image8 errorMap;      // RGBA: red where outside (brighter = further), judged pixels grey
};

// Throws std::invalid_argument when shapes differ.
RangeDiff compareRange(const core::Image8& actual, const Bounds& bounds);

// "412 of 65536 judged pixels outside (first at 37,120 channel 0: got 3, allowed 10..12; worst by
// 9)"; "none of 65536 judged pixels outside".
std::string describe(const RangeDiff& d);

}  // namespace glassay::analysis::aniso
