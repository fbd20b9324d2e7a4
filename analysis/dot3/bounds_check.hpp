#pragma once
// Per-pixel, per-channel comparison of an RGBA8 image against the interval of bytes a conforming
// implementation may produce there, with the distance from the exact value in units of the last
// place (one 8-bit step) and a heat map of that distance.
#include <cstddef>
#include <string>

#include "analysis/image.hpp"

namespace glassay::analysis::dot3 {

// What the reference allows: lo and hi bytes (4 channels each) and the exact value (0..255 units).
struct ByteBounds {
    Image8 lo, hi;
    ImageF exact;
    ByteBounds() = default;
    ByteBounds(int w, int h) : lo(w, h, 4, 0), hi(w, h, 4, 255), exact(w, h, 4, 0.f) {}
};

struct BoundsReport {
    std::size_t failing = 0;   // pixels with at least one channel outside its interval
    std::size_t compared = 0;  // pixels
    // The first failing pixel in row order from the bottom row, and its worst channel.
    int firstX = -1, firstY = -1, channel = -1;
    int actual = 0, lo = 0, hi = 0;
    double exact = 0, distance = 0;  // distance from the exact value, in ulps
    double maxDistance = 0;          // over all pixels and channels, in ulps
    double maxExcess = 0;            // the farthest any value lies outside its interval, in ulps
    Image8 heatMap;  // RGB: green ramps with the distance inside the bound, red outside it
};

// Throws std::invalid_argument when the shapes differ.
BoundsReport checkBounds(const Image8& actual, const ByteBounds& bounds);

// "412 of 65536 pixels (first at 37,120: alpha 200, exact 101.2, allowed [100, 103], 98.8 ulp
// away)"; "none of 65536 pixels".
std::string describe(const BoundsReport& r);

// The allowed interval as images an engineer can look at: the exact values rounded.
Image8 exactImage(const ByteBounds& bounds);

}  // namespace glassay::analysis::dot3
