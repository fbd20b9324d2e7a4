#include <gtest/gtest.h>

#include "reference/dot3/raster.hpp"

namespace glassay::reference::dot3 {
namespace {

TEST(Raster, BarycentricInterpolationAtPixelCenters) {
    // One cell: triangles (00, 10, 11) and (00, 11, 01) over 4 x 4 pixels.
    const Mesh m = gridMesh(
        0, 0, 4, 4, 1, {{0, 0, 0, 255}, {255, 0, 0, 255}, {0, 255, 0, 255}, {255, 255, 0, 255}});
    const auto at = locate(m, 3, 0);  // center (3.5, 0.5): lower-right triangle
    ASSERT_TRUE(at.has_value());
    EXPECT_EQ(at->triangle, 0);
    const ColorInterval c = interpolatedColor(m, *at, false);
    // Red follows x / 4 and green y / 4 on both triangles (the four colors are affine).
    EXPECT_NEAR((c[0].lo + c[0].hi) / 2, 3.5 / 4, 1e-12);
    EXPECT_NEAR((c[1].lo + c[1].hi) / 2, 0.5 / 4, 1e-12);
    EXPECT_GT(c[0].width(), 0.0);
}

TEST(Raster, FlatShadingTakesTheThirdVertex) {
    const Mesh m =
        gridMesh(0, 0, 4, 4, 1, {{1, 1, 1, 1}, {2, 2, 2, 2}, {3, 3, 3, 3}, {4, 4, 4, 4}});
    const auto lower = locate(m, 3, 0), upper = locate(m, 0, 3);
    ASSERT_TRUE(lower && upper);
    EXPECT_DOUBLE_EQ(interpolatedColor(m, *lower, true)[0].lo * 255, 4);  // vertex 11
    EXPECT_DOUBLE_EQ(interpolatedColor(m, *upper, true)[0].lo * 255, 3);  // vertex 01
}

TEST(Raster, GridVerticesAreWholePixels) {
    const Mesh m = gridMesh(10, 0, 100, 100, 3, std::vector<std::array<int, 4>>(16));
    EXPECT_DOUBLE_EQ(m.positions[1].x, 10 + 33);
    EXPECT_DOUBLE_EQ(m.positions[2].x, 10 + 67);
}

TEST(Raster, NearestTexelsNearABoundaryAreBothPossible) {
    EXPECT_EQ(nearestTexels(0.3, 64), std::vector<int>({19}));
    EXPECT_EQ(nearestTexels(0.125, 64), std::vector<int>({7, 8}));
    EXPECT_EQ(nearestTexels(0.0001, 64), std::vector<int>({0}));
}

}  // namespace
}  // namespace glassay::reference::dot3

namespace glassay::reference::dot3 {
namespace {

TEST(Raster, OnASharedEdgeEitherTrianglesFlatColorIsAllowed) {
    // Pixel (1, 1) of a 4 x 4 cell has its center on the diagonal both triangles share.
    const Mesh m =
        gridMesh(0, 0, 4, 4, 1, {{1, 1, 1, 1}, {2, 2, 2, 2}, {30, 30, 30, 30}, {40, 40, 40, 40}});
    EXPECT_EQ(locateAll(m, 1, 1).size(), 2u);
    const auto c = primaryColorAt(m, 1, 1, true);
    ASSERT_TRUE(c.has_value());
    EXPECT_DOUBLE_EQ((*c)[0].lo * 255, 30);
    EXPECT_DOUBLE_EQ((*c)[0].hi * 255, 40);
    EXPECT_FALSE(primaryColorAt(m, 5, 1, true).has_value());
}

}  // namespace
}  // namespace glassay::reference::dot3

namespace glassay::reference::dot3 {
namespace {

TEST(Raster, PerspectiveCorrectWeightsDivideByClipW) {
    // Equation 3.8: window barycentrics (1/2, 1/2, 0) with w = 1 and 3 give weights 3/4 and 1/4.
    Mesh m;
    m.positions = {{0, 0}, {8, 0}, {0, 8}};
    m.triangles = {{0, 1, 2}};
    m.clipW = {1, 3, 1};
    m.colors = {{0, 0, 0, 0}, {255, 255, 255, 255}, {0, 0, 0, 0}};
    const Barycentric at{0, 0.5, 0.5, 0.0};
    const Barycentric p = dataWeights(m, at, Interpolation::PerspectiveCorrect);
    EXPECT_DOUBLE_EQ(p.a, 0.75);
    EXPECT_DOUBLE_EQ(p.b, 0.25);
    EXPECT_DOUBLE_EQ(dataWeights(m, at, Interpolation::ScreenLinear).b, 0.5);
    const ColorInterval c = interpolatedColor(m, at, false);
    EXPECT_NEAR((c[0].lo + c[0].hi) / 2, 0.25, 1e-12);
}

TEST(Raster, FlatShadingUsesTheProvokingVertexGiven) {
    Mesh m = gridMesh(0, 0, 4, 4, 1, {{1, 1, 1, 1}, {2, 2, 2, 2}, {3, 3, 3, 3}, {4, 4, 4, 4}});
    m.provoking = {0, 0};  // vertex 00 for both triangles
    const auto lower = locate(m, 3, 0);
    ASSERT_TRUE(lower);
    EXPECT_DOUBLE_EQ(interpolatedColor(m, *lower, true)[0].lo * 255, 1);
}

TEST(Raster, NearestTexelsOfAnIntervalSpanItsRange) {
    EXPECT_EQ(nearestTexels(Interval{0.26, 0.30}, 16), std::vector<int>({4}));
    EXPECT_EQ(nearestTexels(Interval{0.24, 0.40}, 16), std::vector<int>({3, 4, 5, 6}));
    EXPECT_EQ(nearestTexels(Interval{-0.5, 0.01}, 16), std::vector<int>({0}));
}

}  // namespace
}  // namespace glassay::reference::dot3
