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
    double firstExpected = 0, maxError = 0, bound = 0;
    core::Image8 errorMap;  // RGB: red over the bound, dark grey excluded
};

// Bound in 8-bit units: 1 for the GL's conversion of the blend result to fixed point (glspec21
// 2.14.9, 4.1.8 allow either neighbour of the exact value), 1 for a one-unit error of the final
// readback, (1 - a) for one of the base readback.
double blendBound(double alpha);

// `shadow` is 0 / nonzero per pixel (one channel); `excluded` nonzero where it is unknown.
BlendDiff compareComposite(const core::Image8& actual, const core::Image8& base, const core::Image8& shadow,
                           const core::Image8& excluded, std::array<std::uint8_t, 4> shadowColor);

std::string describe(const BlendDiff& d);

}  // namespace glassay::analysis::stencil
