#include "analysis/stencil/multipass_compare.hpp"

#include <algorithm>
#include <stdexcept>

#include "analysis/stencil/shadow_pass_compare.hpp"

namespace glassay::analysis::stencil {

BlendDiff compareAdditive(const core::Image8& actual, const core::Image8& ambient, const core::Image8& direct,
                          const core::Image8& shadow, const core::Image8& excluded) {
    if (!actual.sameShape(ambient) || !actual.sameShape(direct) || actual.channels != 4 ||
        shadow.width != actual.width || shadow.height != actual.height ||
        !shadow.sameShape(excluded))
        throw std::invalid_argument("multi-pass images differ in shape");
    // Shadowed pixels are never written after the ambient pass: exact there.
    return compareShadowPass(
        actual, shadow, excluded, 0, kAdditiveBound, [&](int x, int y, int c, bool inShadow) {
            const double a = ambient.at(x, y, c);
            return inShadow ? a : std::min(255.0, a + static_cast<double>(direct.at(x, y, c)));
        });
}

core::Image8 additiveComposite(const core::Image8& ambient, const core::Image8& direct, const core::Image8& shadow,
                         const core::Image8& excluded) {
    core::Image8 out = ambient;
    for (std::size_t p = 0; p < shadow.pixelCount(); ++p) {
        for (int c = 0; c < 4; ++c) {
            if (excluded.data[p]) {
                if (c < 3) out.data[4 * p + c] = 128;
            } else if (!shadow.data[p]) {
                out.data[4 * p + c] = static_cast<std::uint8_t>(
                    std::min(255, ambient.data[4 * p + c] + direct.data[4 * p + c]));
            }
        }
    }
    return out;
}

}  // namespace glassay::analysis::stencil
