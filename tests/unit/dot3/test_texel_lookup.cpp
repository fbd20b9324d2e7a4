// texelAt: the texels NEAREST with CLAMP_TO_EDGE may pick at a pixel center (glspec21 3.8.8),
// given exactly as the bytes' values b / 255, or as their hull where the center lies on a texel
// boundary.
#include <gtest/gtest.h>

#include <cstring>

#include "reference/dot3/texel_lookup.hpp"

namespace glassay::reference::dot3 {
namespace {

// A texture whose texel (i, j) holds (10 i, 10 j, i + j, 255).
core::Image8 numbered(int w, int h) {
    core::Image8 t(w, h, 4);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            t.at(i, j, 0) = std::uint8_t(10 * i);
            t.at(i, j, 1) = std::uint8_t(10 * j);
            t.at(i, j, 2) = std::uint8_t(i + j);
            t.at(i, j, 3) = 255;
        }
    return t;
}

void expectExact(const ColorInterval& c, int r, int g, int b, int a) {
    const int bytes[4] = {r, g, b, a};
    for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(c[k].lo, Interval::byte(bytes[k]).lo) << "channel " << k;
        EXPECT_EQ(c[k].hi, Interval::byte(bytes[k]).hi) << "channel " << k;
    }
}

TEST(TexelAt, APixelCenterInsideATexelReadsItsBytesExactly) {
    const core::Image8 tex = numbered(4, 4);
    // 4 texels over 8 pixels from (8, 16): pixel (8 + 2k + m, ...) lies in texel k.
    expectExact(texelAt(tex, 8 + 5, 16 + 2, {8, 16, 8, 8}), 20, 10, 3, 255);
    expectExact(texelAt(tex, 8, 16 + 7, {8, 16, 8, 8}), 0, 30, 3, 255);
}

TEST(TexelAt, ACenterOnATexelBoundaryMayReadEitherSide) {
    const core::Image8 tex = numbered(2, 2);
    // 2 texels over 3 pixels: the center of pixel 1 is s = 0.5, the boundary of texels 0 and 1.
    const ColorInterval c = texelAt(tex, 1, 0, {0, 0, 3, 3});
    EXPECT_EQ(c[0].lo, Interval::byte(0).lo);
    EXPECT_EQ(c[0].hi, Interval::byte(10).hi);
    EXPECT_EQ(c[1].lo, c[1].hi);  // t is inside texel 0
    // On both boundaries: the hull of the four texels.
    const ColorInterval both = texelAt(tex, 1, 1, {0, 0, 3, 3});
    EXPECT_EQ(both[1].lo, Interval::byte(0).lo);
    EXPECT_EQ(both[1].hi, Interval::byte(10).hi);
    EXPECT_EQ(both[2].lo, Interval::byte(0).lo);
    EXPECT_EQ(both[2].hi, Interval::byte(2).hi);
}

TEST(TexelAt, PixelsOutsideTheSpanClampToTheEdgeTexels) {
    const core::Image8 tex = numbered(4, 4);
    expectExact(texelAt(tex, 0, 0, {8, 8, 8, 8}), 0, 0, 0, 255);
    expectExact(texelAt(tex, 100, 3, {8, 8, 8, 8}), 30, 0, 3, 255);
    expectExact(texelAt(tex, 100, 100, {8, 8, 8, 8}), 30, 30, 6, 255);
}

TEST(NearestTexels, IsTexelAtToTheBitInsideAndOutsideItsWindow) {
    const core::Image8 tex = numbered(7, 5);
    // Spans that put pixel centers on texel boundaries (7 texels over 14 and 21 pixels, 5 over
    // 10), and one offset inside the window.
    for (const WindowSpan span :
         {WindowSpan{0, 0, 21, 10}, WindowSpan{3, 2, 14, 10}, WindowSpan{0, 0, 40, 30}}) {
        const NearestTexels texels(tex, span, 40, 30);
        for (int y = -2; y < 32; ++y)
            for (int x = -2; x < 42; ++x) {
                const ColorInterval a = texels.at(x, y), b = texelAt(tex, x, y, span);
                ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << x << "," << y;
            }
    }
}

}  // namespace
}  // namespace glassay::reference::dot3
