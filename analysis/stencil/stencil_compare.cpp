#include "analysis/stencil/stencil_compare.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/stencil/excluded_walk.hpp"

namespace glassay::analysis::stencil {

MaskedDiff compareMasked(const core::Image8& actual, const core::Image8& expected, const core::Image8& excluded) {
    if (!actual.sameShape(expected) || !actual.sameShape(excluded) || actual.channels != 1)
        throw std::invalid_argument("stencil images must be one channel of the same size");
    MaskedDiff d;
    d.errorMap = core::Image8(actual.width, actual.height, 3);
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

core::Image8 falseColor(const core::Image8& stencil, const core::Image8* excluded) {
    // One colour per stencil value, and the two greys of the excluded checkerboard, computed
    // once: per pixel only a look-up remains.
    auto to8 = [](double c) { return static_cast<std::uint8_t>(std::lround(c * 255)); };
    std::uint8_t palette[256][3] = {};
    for (int v = 1; v < 256; ++v) {
        double rgb[3] = {1, 1, 1};
        if (v != 255) {
            // Golden-angle hues keep neighbouring counts apart.
            const double h = std::fmod(v * 0.618034, 1.0) * 6;
            const int i = static_cast<int>(h);
            const double f = h - i;
            const double table[6][3] = {{1, f, 0},     {1 - f, 1, 0}, {0, 1, f},
                                        {0, 1 - f, 1}, {f, 0, 1},     {1, 0, 1 - f}};
            for (int c = 0; c < 3; ++c) rgb[c] = 0.25 + 0.75 * table[i][c];
        }
        for (int c = 0; c < 3; ++c) palette[v][c] = to8(rgb[c]);
    }
    const std::uint8_t dark = to8(0.35), light = to8(0.55);
    core::Image8 out(stencil.width, stencil.height, 3);
    for (int y = 0; y < stencil.height; ++y) {
        for (int x = 0; x < stencil.width; ++x) {
            std::uint8_t* o = &out.at(x, y);
            if (excluded && excluded->at(x, y)) {
                o[0] = o[1] = o[2] = ((x / 4 + y / 4) % 2) ? dark : light;
            } else {
                const std::uint8_t* c = palette[stencil.at(x, y)];
                o[0] = c[0];
                o[1] = c[1];
                o[2] = c[2];
            }
        }
    }
    return out;
}

}  // namespace glassay::analysis::stencil
