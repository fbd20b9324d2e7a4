#include "analysis/stencil/stencil_compare.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/stencil/excluded_walk.hpp"

namespace glassay::analysis::stencil {

MaskedDiff compareMasked(const Image8& actual, const Image8& expected, const Image8& excluded) {
    if (!actual.sameShape(expected) || !actual.sameShape(excluded) || actual.channels != 1)
        throw std::invalid_argument("stencil images must be one channel of the same size");
    MaskedDiff d;
    d.errorMap = Image8(actual.width, actual.height, 3);
    d.excluded = forEachIncluded(excluded, d.errorMap, [&](int x, int y) {
        ++d.compared;
        if (actual.at(x, y) == expected.at(x, y)) return;
        if (d.mismatches++ == 0) {
            d.firstX = x;
            d.firstY = y;
            d.firstActual = actual.at(x, y);
            d.firstExpected = expected.at(x, y);
        }
        d.errorMap.at(x, y, 0) = 255;
    });
    return d;
}

std::string describe(const MaskedDiff& d) {
    if (d.mismatches == 0)
        return fmt::format("all {} compared pixels match ({} at edges or depth ties excluded)",
                           d.compared, d.excluded);
    return fmt::format("{} of {} compared pixels differ (first at {},{}: got {}, expected {})",
                       d.mismatches, d.compared, d.firstX, d.firstY, d.firstActual,
                       d.firstExpected);
}

Image8 falseColor(const Image8& stencil, const Image8* excluded) {
    Image8 out(stencil.width, stencil.height, 3);
    for (int y = 0; y < stencil.height; ++y) {
        for (int x = 0; x < stencil.width; ++x) {
            const int v = stencil.at(x, y);
            double rgb[3] = {0, 0, 0};
            if (excluded && excluded->at(x, y)) {
                const double g = ((x / 4 + y / 4) % 2) ? 0.35 : 0.55;
                rgb[0] = rgb[1] = rgb[2] = g;
            } else if (v == 255) {
                rgb[0] = rgb[1] = rgb[2] = 1;
            } else if (v != 0) {
                // Golden-angle hues keep neighbouring counts apart.
                const double h = std::fmod(v * 0.618034, 1.0) * 6;
                const int i = static_cast<int>(h);
                const double f = h - i;
                const double table[6][3] = {{1, f, 0},     {1 - f, 1, 0}, {0, 1, f},
                                            {0, 1 - f, 1}, {f, 0, 1},     {1, 0, 1 - f}};
                for (int c = 0; c < 3; ++c) rgb[c] = 0.25 + 0.75 * table[i][c];
            }
            for (int c = 0; c < 3; ++c)
                out.at(x, y, c) = static_cast<std::uint8_t>(std::lround(rgb[c] * 255));
        }
    }
    return out;
}

}  // namespace glassay::analysis::stencil
