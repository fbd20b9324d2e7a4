#include "analysis/stencil/lattice_compare.hpp"

#include <cstdlib>
#include <stdexcept>

namespace glassay::analysis::stencil {

namespace {

bool near(const core::Image8& color, int x, int y, std::array<std::uint8_t, 4> c) {
    for (int k = 0; k < 4; ++k)
        if (std::abs(color.at(x, y, k) - c[k]) > kReadbackUnits) return false;
    return true;
}

}  // namespace

LatticeDiff compareLattice(const core::Image8& actualStencil, const core::Image8& expectedStencil,
                           const core::Image8& actualColor, const core::Image8& expectedWritten,
                           const std::vector<TileRect>& tiles,
                           std::array<std::uint8_t, 4> drawColor,
                           std::array<std::uint8_t, 4> clearColor) {
    if (!actualStencil.sameShape(expectedStencil) || !actualStencil.sameShape(expectedWritten) ||
        actualStencil.channels != 1 || actualColor.channels != 4 ||
        actualColor.width != actualStencil.width || actualColor.height != actualStencil.height)
        throw std::invalid_argument("lattice images differ in shape");
    LatticeDiff d;
    d.errorMap = core::Image8(actualStencil.width, actualStencil.height, 3);
    d.tiles.resize(tiles.size());
    for (std::size_t i = 0; i < tiles.size(); ++i) {
        const TileRect& r = tiles[i];
        TileDiff& t = d.tiles[i];
        for (int y = r.y; y < r.y + r.height; ++y) {
            for (int x = r.x; x < r.x + r.width; ++x) {
                ++t.pixels;
                const int a = actualStencil.at(x, y), e = expectedStencil.at(x, y);
                if (a != e) {
                    if (t.stencilMismatches++ == 0) {
                        t.firstX = x;
                        t.firstY = y;
                        t.firstActual = a;
                        t.firstExpected = e;
                    }
                    d.errorMap.at(x, y, 0) = 255;
                }
                const bool written = expectedWritten.at(x, y) != 0;
                if (near(actualColor, x, y, written ? drawColor : clearColor)) continue;
                std::size_t& count = written ? t.missingWrites : t.wroteWhenRejected;
                if (t.missingWrites + t.wroteWhenRejected == 0) {
                    t.colorX = x;
                    t.colorY = y;
                }
                ++count;
                d.errorMap.at(x, y, 2) = 255;
            }
        }
        d.compared += t.pixels;
        d.stencilMismatches += t.stencilMismatches;
        d.colorMismatches += t.missingWrites + t.wroteWhenRejected;
    }
    return d;
}

}  // namespace glassay::analysis::stencil
