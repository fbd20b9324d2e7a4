#pragma once
// Exact comparison of a stencil readback against the reference where the reference is exact,
// and the false-colour maps a person looks at.
#include <cstddef>
#include <string>

#include "core/image.hpp"

namespace glassay::analysis::stencil {

struct MaskedDiff {
    std::size_t compared = 0, excluded = 0, mismatches = 0;
    int firstX = -1, firstY = -1, firstActual = 0, firstExpected = 0;
    core::Image8 errorMap;  // RGB: red where they differ, dark grey where excluded, black elsewhere
};

// `excluded` is nonzero where the reference leaves the value open; those pixels are not compared.
MaskedDiff compareMasked(const core::Image8& actual, const core::Image8& expected, const core::Image8& excluded);

// "412 of 65000 compared pixels differ (first at 37,120: got 3, expected 1)".
std::string describe(const MaskedDiff& d);

// Stencil values as colours: 0 black, 255 white, others a distinct hue each; where `excluded`
// is given and nonzero, a checker of greys.
core::Image8 falseColor(const core::Image8& stencil, const core::Image8* excluded = nullptr);

}  // namespace glassay::analysis::stencil
