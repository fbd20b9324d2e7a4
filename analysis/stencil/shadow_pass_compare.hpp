#pragma once
// What the single-pass blend (blend_compare) and the multi-pass sum (multipass_compare) checks
// share: per included pixel, each RGBA channel against its expected value, with one tolerance in
// the shadow the reference stencil marks and another outside it.
#include <algorithm>
#include <cmath>

#include "analysis/stencil/blend_compare.hpp"
#include "analysis/stencil/excluded_walk.hpp"

namespace glassay::analysis::stencil {

// `expected(x, y, c, inShadow)` is the exact value of channel c. One of the two tolerances is 0:
// the pass that does not write a pixel must leave it exactly as it was read back before; the
// other is the reported bound. The caller has checked the images' shapes.
template <class Expected>
BlendDiff compareShadowPass(const core::Image8& actual, const core::Image8& shadow,
                            const core::Image8& excluded, double shadowTolerance,
                            double litTolerance, Expected&& expected) {
    BlendDiff d;
    d.bound = std::max(shadowTolerance, litTolerance);
    d.shadowBound = shadowTolerance;
    d.litBound = litTolerance;
    d.errorMap = core::Image8(actual.width, actual.height, 3);
    d.excluded = forEachIncluded(excluded, d.errorMap, [&](int x, int y) {
        ++d.compared;
        const bool inShadow = shadow.at(x, y) != 0;
        d.shadowed += inShadow;
        const double tolerance = inShadow ? shadowTolerance : litTolerance;
        bool bad = false;
        for (int c = 0; c < 4; ++c) {
            const double e = expected(x, y, c, inShadow);
            const double err = std::abs(actual.at(x, y, c) - e);
            d.maxError = std::max(d.maxError, err);
            if (err <= tolerance) continue;
            if (!bad && d.mismatches == 0) {
                d.firstX = x;
                d.firstY = y;
                d.firstChannel = c;
                d.firstActual = actual.at(x, y, c);
                d.firstExpected = e;
                d.firstInShadow = inShadow;
                d.firstBound = tolerance;
            }
            bad = true;
        }
        if (bad) {
            ++d.mismatches;
            d.errorMap.at(x, y, 0) = 255;
        }
    });
    return d;
}

}  // namespace glassay::analysis::stencil
