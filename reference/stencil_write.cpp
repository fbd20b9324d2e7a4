#include "reference/stencil_write.hpp"

namespace glassay::reference {

void clearStencil(core::Image8& stencil, core::Rect scissor, std::uint8_t value, std::uint8_t mask) {
    for (int y = 0; y < stencil.height; ++y)
        for (int x = 0; x < stencil.width; ++x)
            if (scissor.contains(x, y))
                stencil.at(x, y) = maskedStencilWrite(stencil.at(x, y), value, mask);
}

}  // namespace glassay::reference
