#pragma once
// The rows of the groups dot3.arb and dot3.ext (arb.cpp, ext.cpp): DOT3_RGB or DOT3_RGBA under
// one token set with one RGB_SCALE, every ALPHA_SCALE in bands of one image.
#include <string>

#include "harness/case.hpp"
#include "reference/dot3/combiner.hpp"

namespace glassay::cases::dot3 {

struct TokenSetCase {
    reference::dot3::TokenSet tokens;
    reference::dot3::Function function;  // Dot3Rgb or Dot3Rgba
    int rgbScale;                        // 1, 2 or 4

    // "dot3.arb.dot3_rgba_scale2"
    std::string id() const;
    std::string description() const;
    Requirements requirements() const;
};

Verdict tokenSetCase(CaseContext& ctx, const TokenSetCase& c);

}  // namespace glassay::cases::dot3
