#pragma once
// Exact comparison of two images of the same shape, for values the spec fixes bit for bit
// (stencil indices, decoded coordinates).
#include <cstddef>
#include <string>

#include "core/image.hpp"

namespace glassay::analysis {

struct ExactDiff {
    std::size_t mismatches = 0;
    std::size_t compared = 0;
    int firstX = -1, firstY = -1;            // first mismatch in row order from the bottom row
    int firstActual = 0, firstExpected = 0;  // channel 0 values there
    core::Image8 errorMap;  // one channel: 255 where any channel differs, 0 elsewhere
};

// Throws std::invalid_argument when the shapes differ.
ExactDiff compareExact(const core::Image8& actual, const core::Image8& expected);

// actual - expected per channel, as floats: the signed error where an 8-bit image cannot hold it.
core::ImageF difference(const core::Image8& actual, const core::Image8& expected);

// "412 of 65536 pixels (first at 37,120: got 3, expected 1)"; "none of 65536 pixels".
std::string describe(const ExactDiff& d);

}  // namespace glassay::analysis
