#pragma once
// Compares a filtered drawing with a per-pixel interval of allowed colors: the check of the cube
// edge-filtering cases, where LINEAR blends texels and no single texel can be decoded.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "core/image.hpp"

namespace glassay::analysis::cubemap {

struct AllowedColor {
    enum Kind { Unchecked, Checked, MayBeEmpty } kind = Unchecked;  // MayBeEmpty: or background
    std::array<double, 4> lo{}, hi{};                               // 8-bit units, before rounding
};

struct FilterCheck {
    std::size_t checked = 0, errors = 0;
    int firstX = -1, firstY = -1;
    double worstExcess = 0;  // 8-bit units beyond the interval plus tolerance, at worst
    core::Image8 errorMap;   // RGB: red where a pixel lies outside its interval
    // RGBA: the middle of each pixel's allowed interval per channel, rounded; mid grey (128) where
    // the pixel is not judged. What the drawing should look like, beside the actual image.
    core::Image8 expected;
};

// The caption of FilterCheck::expected in the report.
inline constexpr const char* kMiddleOfIntervalCaption =
    "expected: the middle of the allowed interval per pixel and channel, rounded; mid grey "
    "where the pixel is not judged";

// A pixel passes when every channel lies within [lo - tolerance, hi + tolerance]; a MayBeEmpty
// pixel also passes as background (alpha below one half: the harness clears to 0).
FilterCheck checkFilteredColors(const core::Image8& actual,
                                const std::vector<AllowedColor>& allowed, double tolerance);

// The same for rows [y0, y1) only, `allowed` holding those rows (row y0 first), added to
// `check`: a caller that makes the intervals a band of rows at a time calls this per band, from
// the bottom row up, and needs no interval buffer the size of the drawing.
void checkFilteredRows(const core::Image8& actual, int y0, int y1,
                       std::span<const AllowedColor> allowed, double tolerance, FilterCheck& check);

}  // namespace glassay::analysis::cubemap
