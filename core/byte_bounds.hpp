#pragma once
// The bytes a conforming implementation may produce at each pixel of an RGBA8 image: an interval
// [lo, hi] per channel, with the exact value it rounds from (in 0..255 units). reference/ computes
// it; analysis/ checks a readback against it.
#include "core/image.hpp"

namespace glassay::core {

struct ByteBounds {
    Image8 lo, hi;
    ImageF exact;
    ByteBounds() = default;
    ByteBounds(int w, int h) : lo(w, h, 4, 0), hi(w, h, 4, 255), exact(w, h, 4, 0.f) {}
};

}  // namespace glassay::core
