#pragma once
// Tile-by-tile comparison of a stencil-semantics round: the stencil values exactly, and the colour
// buffer for which fragments were let through. Each tile holds one draw, so a tile's first wrong
// pixel names the state that broke.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/image.hpp"

namespace glassay::analysis::stencil {

struct TileRect {
    int x, y, width, height;
};

struct TileDiff {
    std::size_t pixels = 0;
    std::size_t stencilMismatches = 0;
    int firstX = -1, firstY = -1, firstActual = 0, firstExpected = 0;
    // Colour: fragments that wrote where they must have been rejected, and the reverse.
    std::size_t wroteWhenRejected = 0, missingWrites = 0;
    int colorX = -1, colorY = -1;
    bool ok() const {
        return stencilMismatches == 0 && wroteWhenRejected == 0 && missingWrites == 0;
    }
};

struct LatticeDiff {
    std::vector<TileDiff> tiles;  // one per rect, in order
    std::size_t stencilMismatches = 0, colorMismatches = 0, compared = 0;
    core::Image8 errorMap;  // RGB: red where the stencil differs, blue where only the colour does
};

// Colours are exact (0 and 255 convert exactly, glspec21 2.14.9); `readbackUnits` (one unit) is
// what a readback may add. A pixel counts as written when every channel is within it of
// `drawColor`, untouched when within it of `clearColor`; anything else is wrong either way.
inline constexpr int kReadbackUnits = 1;

LatticeDiff compareLattice(const core::Image8& actualStencil, const core::Image8& expectedStencil,
                           const core::Image8& actualColor, const core::Image8& expectedWritten,
                           const std::vector<TileRect>& tiles,
                           std::array<std::uint8_t, 4> drawColor,
                           std::array<std::uint8_t, 4> clearColor);

}  // namespace glassay::analysis::stencil
