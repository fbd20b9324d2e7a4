#pragma once
// What a stencil write leaves behind (glspec21 4.2.2 Fine Control of Buffer Updates: the write
// mask selects which bits of the stencil value are written; 4.2.3 Clear honours it and the
// scissor).
#include <cstdint>

#include "core/image.hpp"
#include "core/rect.hpp"

namespace glassay::reference {

constexpr std::uint8_t maskedStencilWrite(std::uint8_t old, std::uint8_t value, std::uint8_t mask) {
    return static_cast<std::uint8_t>((old & ~mask) | (value & mask));
}

// Applies a scissored, masked stencil clear to `stencil` (one channel).
void clearStencil(core::Image8& stencil, core::Rect scissor, std::uint8_t value, std::uint8_t mask);

}  // namespace glassay::reference
