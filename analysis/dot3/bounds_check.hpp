#pragma once
// Per-pixel, per-channel comparison of an RGBA8 image against the interval of bytes a conforming
// implementation may produce there, with the distance from the exact value in units of the last
// place (one 8-bit step) and a heat map of that distance.
#include <cstddef>
#include <string>

#include "core/byte_bounds.hpp"

namespace glassay::analysis::dot3 {

struct BoundsReport {
    std::size_t failing = 0;   // pixels with at least one channel outside its interval
    std::size_t compared = 0;  // pixels
    // The first failing pixel in row order from the bottom row, and its worst channel.
    int firstX = -1, firstY = -1, channel = -1;
    int actual = 0, lo = 0, hi = 0;
    double exact = 0, distance = 0;  // distance from the exact value, in ulps
    double maxDistance = 0;          // over all pixels and channels, in ulps
    double maxExcess = 0;            // the farthest any value lies outside its interval, in ulps
    core::Image8 heatMap;  // RGB: green ramps with the distance inside the bound, red outside it
};

// Throws std::invalid_argument when the shapes differ.
BoundsReport checkBounds(const core::Image8& actual, const core::ByteBounds& bounds);

// "412 of 65536 pixels (first at 37,120: alpha 200, exact 101.2, allowed [100, 103], 98.8 ulp
// away)"; "none of 65536 pixels".
std::string describe(const BoundsReport& r);

// The allowed interval as images an engineer can look at: the exact values rounded.
core::Image8 exactImage(const core::ByteBounds& bounds);

}  // namespace glassay::analysis::dot3
