#include "analysis/stencil/blend_compare.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace glassay::analysis::stencil {

double blendBound(double alpha) {
    return 1 + 1 + (1 - alpha);
}

BlendDiff compareComposite(const Image8& actual, const Image8& base, const Image8& shadow,
                           const Image8& excluded, std::array<std::uint8_t, 4> shadowColor) {
    if (!actual.sameShape(base) || actual.channels != 4 || shadow.width != actual.width ||
        shadow.height != actual.height || !shadow.sameShape(excluded))
        throw std::invalid_argument("composite images differ in shape");
    const double a = shadowColor[3] / 255.0;
    BlendDiff d;
    d.bound = blendBound(a);
    d.errorMap = Image8(actual.width, actual.height, 3);
    for (int y = 0; y < actual.height; ++y) {
        for (int x = 0; x < actual.width; ++x) {
            if (excluded.at(x, y)) {
                ++d.excluded;
                for (int c = 0; c < 3; ++c) d.errorMap.at(x, y, c) = 64;
                continue;
            }
            ++d.compared;
            const bool inShadow = shadow.at(x, y) != 0;
            d.shadowed += inShadow;
            bool bad = false;
            for (int c = 0; c < 4; ++c) {
                const double b = base.at(x, y, c);
                // Unshaded pixels are never written: they read back exactly as before.
                const double expected = inShadow ? b * (1 - a) + shadowColor[c] * a : b;
                const double err = std::abs(actual.at(x, y, c) - expected);
                d.maxError = std::max(d.maxError, err);
                if (err <= (inShadow ? d.bound : 0)) continue;
                if (!bad && d.mismatches == 0) {
                    d.firstX = x;
                    d.firstY = y;
                    d.firstChannel = c;
                    d.firstActual = actual.at(x, y, c);
                    d.firstExpected = expected;
                }
                bad = true;
            }
            if (bad) {
                ++d.mismatches;
                d.errorMap.at(x, y, 0) = 255;
            }
        }
    }
    return d;
}

std::string describe(const BlendDiff& d) {
    if (d.mismatches == 0)
        return fmt::format("all {} compared pixels ({} shadowed) within {:.2f} units (max {:.2f})",
                           d.compared, d.shadowed, d.bound, d.maxError);
    return fmt::format(
        "{} of {} compared pixels off the composite (first at {},{} channel {}: got {}, "
        "expected {:.2f} within {:.2f})",
        d.mismatches, d.compared, d.firstX, d.firstY, d.firstChannel, d.firstActual,
        d.firstExpected, d.bound);
}

}  // namespace glassay::analysis::stencil
