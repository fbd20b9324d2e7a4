#pragma once
// The shadowed image against the reference composite: where the reference stencil marks shadow,
// base * (1 - a) + shadow * a per channel (BlendFunc(SRC_ALPHA, ONE_MINUS_SRC_ALPHA), glspec21
// 4.1.8); elsewhere the base unchanged. `base` is the scene read back before shading.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/image.hpp"

namespace glassay::analysis::stencil {

struct BlendDiff {
    std::size_t compared = 0, excluded = 0, shadowed = 0, mismatches = 0;
    int firstX = -1, firstY = -1, firstChannel = 0, firstActual = 0;
    double firstExpected = 0, maxError = 0, bound = 0;  // bound: the larger of the two below
    // The bound in the shadow the reference stencil marks and outside it: one is 0, since the
    // pass that does not write a pixel must leave it exactly as it was read back.
    double shadowBound = 0, litBound = 0;
    bool firstInShadow = false;
    double firstBound = 0;  // the bound that applied at the first mismatch
    core::Image8 errorMap;  // RGB: red over the bound, dark grey excluded
};

// Bound in 8-bit units: 1 for the GL's conversion of the blend result to fixed point (glspec21
// 2.14.9, 4.1.8 allow either neighbour of the exact value), 1 for a one-unit error of the final
// readback, (1 - a) for one of the base readback.
double blendBound(double alpha);

// `shadow` is 0 / nonzero per pixel (one channel); `excluded` nonzero where it is unknown.
BlendDiff compareComposite(const core::Image8& actual, const core::Image8& base,
                           const core::Image8& shadow, const core::Image8& excluded,
                           std::array<std::uint8_t, 4> shadowColor);

// Each message cites the bound of the pixel it names: "got 106, expected 107.00 exactly (not in
// shadow: left as read back before)" where the bound is 0, never the other region's bound.
std::string describe(const BlendDiff& d);

}  // namespace glassay::analysis::stencil
