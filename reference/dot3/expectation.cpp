#include "reference/dot3/expectation.hpp"

#include "reference/dot3/precision.hpp"

namespace glassay::reference::dot3 {

analysis::dot3::ByteBounds expectChain(int width, int height, const PixelSetupFn& setup,
                                       const Freedom& freedom) {
    analysis::dot3::ByteBounds b(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const PixelSetup p = setup(x, y);
            if (!p.stages) {
                for (int c = 0; c < 4; ++c) {
                    // Cleared to 0 (the harness clears the FBO); one unit for the readback.
                    b.lo.at(x, y, c) = 0;
                    b.hi.at(x, y, c) = kFinalSlackUnits;
                    b.exact.at(x, y, c) = 0;
                }
                continue;
            }
            const ColorInterval r = evaluateChain(*p.stages, p.fragment, freedom);
            const auto exact = exactChain(*p.stages, p.fragment, freedom);
            for (int c = 0; c < 4; ++c) {
                const ByteRange range = allowedBytes(r[c]);
                b.lo.at(x, y, c) = static_cast<std::uint8_t>(p.mayKeepClear ? 0 : range.lo);
                b.hi.at(x, y, c) = static_cast<std::uint8_t>(range.hi);
                b.exact.at(x, y, c) = static_cast<float>(exact[c] * 255.0);
            }
        }
    return b;
}

}  // namespace glassay::reference::dot3
