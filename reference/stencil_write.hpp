#pragma once
// What a stencil write leaves behind (glspec21 4.2.2 Fine Control of Buffer Updates: the write
// mask selects which bits of the stencil value are written; 4.2.3 Clear honours it and the
// scissor).
#include <cstdint>

#include "analysis/image.hpp"

namespace glassay::reference {

constexpr std::uint8_t maskedStencilWrite(std::uint8_t old, std::uint8_t value, std::uint8_t mask) {
    return static_cast<std::uint8_t>((old & ~mask) | (value & mask));
}

struct Rect {
    int x, y, width, height;
    bool contains(int px, int py) const {
        return px >= x && py >= y && px < x + width && py < y + height;
    }
};

// Applies a scissored, masked stencil clear to `stencil` (one channel).
void clearStencil(analysis::Image8& stencil, Rect scissor, std::uint8_t value, std::uint8_t mask);

}  // namespace glassay::reference
