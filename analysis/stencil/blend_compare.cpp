#include "analysis/stencil/blend_compare.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "analysis/stencil/shadow_pass_compare.hpp"

namespace glassay::analysis::stencil {

double blendBound(double alpha) {
    return 1 + 1 + (1 - alpha);
}

BlendDiff compareComposite(const core::Image8& actual, const core::Image8& base,
                           const core::Image8& shadow, const core::Image8& excluded,
                           std::array<std::uint8_t, 4> shadowColor) {
    if (!actual.sameShape(base) || actual.channels != 4 || shadow.width != actual.width ||
        shadow.height != actual.height || !shadow.sameShape(excluded))
        throw std::invalid_argument("composite images differ in shape");
    const double a = shadowColor[3] / 255.0;
    // Unshaded pixels are never written: they read back exactly as before.
    return compareShadowPass(actual, shadow, excluded, blendBound(a), 0,
                             [&](int x, int y, int c, bool inShadow) {
                                 const double b = base.at(x, y, c);
                                 return inShadow ? b * (1 - a) + shadowColor[c] * a : b;
                             });
}

namespace {

// "within 2.50 units", or "exactly" where the bound is 0.
std::string boundText(double bound) {
    return bound == 0 ? "exactly" : fmt::format("within {:.2f} units", bound);
}

}  // namespace

std::string describe(const BlendDiff& d) {
    if (d.mismatches == 0)
        return fmt::format(
            "all {} compared pixels match: the {} shadowed {}, the other {} {} (max error {:.2f})",
            d.compared, d.shadowed, boundText(d.shadowBound), d.compared - d.shadowed,
            boundText(d.litBound), d.maxError);
    const std::string region = d.firstInShadow ? "in shadow" : "not in shadow";
    const std::string bound = d.firstBound == 0
                                  ? fmt::format("exactly ({}: left as read back before)", region)
                                  : fmt::format("within {:.2f} ({})", d.firstBound, region);
    return fmt::format(
        "{} of {} compared pixels off the composite (first at {},{} channel {}: got {}, "
        "expected {:.2f} {})",
        d.mismatches, d.compared, d.firstX, d.firstY, d.firstChannel, d.firstActual,
        d.firstExpected, bound);
}

}  // namespace glassay::analysis::stencil
