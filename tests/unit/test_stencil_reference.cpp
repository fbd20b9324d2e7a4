#include <gtest/gtest.h>

#include "reference/stencil_write.hpp"

namespace glassay::reference {
namespace {

TEST(StencilWrite, TheMaskSelectsTheBitsWritten) {
    EXPECT_EQ(maskedStencilWrite(0xA5, 0x3C, 0xFF), 0x3C);
    EXPECT_EQ(maskedStencilWrite(0xA5, 0x3C, 0x0F), 0xAC);
    EXPECT_EQ(maskedStencilWrite(0xA5, 0x3C, 0x00), 0xA5);
}

TEST(StencilWrite, ClearTouchesOnlyTheScissorRectangle) {
    core::Image8 s(4, 4, 1, 0);
    clearStencil(s, {1, 1, 2, 2}, 0xFF, 0x0F);
    EXPECT_EQ(s.at(0, 0), 0);
    EXPECT_EQ(s.at(1, 1), 0x0F);
    EXPECT_EQ(s.at(2, 2), 0x0F);
    EXPECT_EQ(s.at(3, 3), 0);
    EXPECT_EQ(s.at(3, 1), 0);
}

}  // namespace
}  // namespace glassay::reference
