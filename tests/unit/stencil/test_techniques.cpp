// Each technique's rule on hand-set counts: parity, saturation, wrapping, the write mask.
#include <gtest/gtest.h>

#include "reference/stencil/techniques.hpp"

namespace glassay::reference::stencil {
namespace {

Crossings onePixel(int fp, int bp, int ff, int bf, std::uint8_t flags = 0) {
    Crossings c;
    c.width = c.height = 1;
    c.frontPass = {static_cast<std::uint16_t>(fp)};
    c.backPass = {static_cast<std::uint16_t>(bp)};
    c.frontFail = {static_cast<std::uint16_t>(ff)};
    c.backFail = {static_cast<std::uint16_t>(bf)};
    c.flags = {flags};
    return c;
}

int value(const Crossings& c, Technique t, int layers = 1, std::uint8_t mask = 0xFF) {
    return expectedStencil(c, t, layers, mask).stencil.data[0];
}

TEST(Techniques, InvertIsParity) {
    EXPECT_EQ(value(onePixel(1, 0, 5, 5), Technique::InvertDepthPass), 255);
    EXPECT_EQ(value(onePixel(1, 1, 0, 0), Technique::InvertDepthPass), 0);
    EXPECT_EQ(value(onePixel(2, 1, 0, 0), Technique::InvertDepthPass), 255);
    EXPECT_EQ(value(onePixel(2, 1, 0, 0), Technique::InvertDepthPass, 2), 0);
    EXPECT_EQ(value(onePixel(1, 0, 0, 0), Technique::InvertDepthPass, 1, 0x01), 1);
}

TEST(Techniques, SaturatingPassesClampEachPass) {
    EXPECT_EQ(value(onePixel(2, 1, 0, 0), Technique::ZPassSaturating), 1);
    EXPECT_EQ(value(onePixel(0, 1, 0, 0), Technique::ZPassSaturating), 0);
    // 300 increments stick at 255; 300 decrements then reach 0.
    EXPECT_EQ(value(onePixel(1, 1, 0, 0), Technique::ZPassSaturating, 300), 0);
    EXPECT_EQ(value(onePixel(1, 0, 0, 0), Technique::ZPassSaturating, 300), 255);
    EXPECT_EQ(value(onePixel(2, 1, 0, 0), Technique::ZPassSaturating, 300), 0);
    EXPECT_EQ(value(onePixel(0, 0, 1, 2), Technique::ZFailSaturating), 1);
    EXPECT_EQ(value(onePixel(0, 0, 2, 1), Technique::ZFailSaturating), 0);
}

TEST(Techniques, WrappingIsModulo256) {
    EXPECT_EQ(value(onePixel(0, 1, 0, 0), Technique::ZPassWrapping), 255);
    EXPECT_EQ(value(onePixel(1, 0, 0, 0), Technique::ZPassWrapping, 300), 44);
    EXPECT_EQ(value(onePixel(2, 1, 0, 0), Technique::ZPassWrapping, 300), 44);
    EXPECT_EQ(value(onePixel(0, 0, 1, 0), Technique::ZFailWrapping), 255);
}

TEST(Techniques, ExcludedPixelsAreCountedNotPredicted) {
    const ExpectedStencil e =
        expectedStencil(onePixel(1, 0, 0, 0, kEdge), Technique::InvertDepthPass);
    EXPECT_EQ(e.excluded.data[0], kEdge);
    EXPECT_EQ(e.edgePixels, 1u);
    EXPECT_EQ(e.depthPixels, 0u);
}

TEST(Techniques, MarginFollowsSubpixelBits) {
    EXPECT_DOUBLE_EQ(edgeMarginFor(8), 1.0 / 256 + 1.0 / 256);
    EXPECT_DOUBLE_EQ(edgeMarginFor(4), 1.0 / 16 + 1.0 / 256);
}

}  // namespace
}  // namespace glassay::reference::stencil
