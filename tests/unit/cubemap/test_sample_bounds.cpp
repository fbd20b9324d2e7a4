// The allowed faces and texels within the precision bound, and the pixel expectations.
#include <gtest/gtest.h>

#include "reference/cubemap/explicit_scene.hpp"
#include "reference/cubemap/face_selection.hpp"
#include "reference/cubemap/sample_bounds.hpp"

namespace glassay::reference::cubemap {
namespace {

TEST(SampleBounds, AClearDirectionAllowsOneFaceAndOneTexel) {
    // +X, sc = -rz = -0.3 -> s = 0.35 -> i = floor(5.6) = 5; tc = -ry = -0.1 -> t = 0.45 -> j = 7.
    const AllowedSamples a = allowedSamples({1, 0.1, 0.3}, glm::dvec3(1e-6), 16, 1e-5);
    ASSERT_EQ(a.count, 1);
    EXPECT_EQ(a.faces[0].face, PosX);
    EXPECT_EQ(a.faces[0].iMin, 5);
    EXPECT_EQ(a.faces[0].iMax, 5);
    EXPECT_EQ(a.faces[0].jMin, 7);
    EXPECT_EQ(a.faces[0].jMax, 7);
}

TEST(SampleBounds, ATexelBoundaryAllowsBothNeighbours) {
    // s = 0.25 exactly on the boundary between texels 3 and 4 of 16.
    const AllowedSamples a = allowedSamples({1, 0.1, 0.5}, glm::dvec3(1e-6), 16, 1e-5);
    ASSERT_EQ(a.count, 1);
    EXPECT_EQ(a.faces[0].iMin, 3);
    EXPECT_EQ(a.faces[0].iMax, 4);
}

TEST(SampleBounds, ATieAllowsEveryTiedFace) {
    const AllowedSamples a = allowedSamples({1, -1, 0.5}, glm::dvec3(1e-6), 16, 1e-5);
    ASSERT_EQ(a.count, 2);
    EXPECT_TRUE(a.allowsFace(PosX));
    EXPECT_TRUE(a.allowsFace(NegY));
    EXPECT_FALSE(a.allowsFace(NegX));
    const AllowedSamples corner = allowedSamples({-1, -1, -1}, glm::dvec3(1e-6), 8, 1e-5);
    EXPECT_EQ(corner.count, 3);
}

TEST(SampleBounds, TheBoundDecidesWhatCountsAsATie) {
    EXPECT_EQ(allowedSamples({1, 0.999, 0}, glm::dvec3(1e-4), 16, 1e-5).count, 1);
    EXPECT_EQ(allowedSamples({1, 0.9999, 0}, glm::dvec3(1e-4), 16, 1e-5).count, 2);
}

TEST(SampleBounds, EdgesClampToTheFace) {
    const AllowedSamples a = allowedSamples({1, 1, 1}, glm::dvec3(1e-6), 16, 1e-5);
    ASSERT_TRUE(a.allowsFace(PosX));
    // sc = -1, tc = -1: texel (0, 0) of +X.
    EXPECT_TRUE(a.contains(PosX, 0, 0));
    EXPECT_FALSE(a.contains(PosX, 15, 0));
}

TEST(PixelExpectations, AFaceTileShowsItsFaceInTheMiddleAndNeighboursAtItsEdges) {
    ExplicitScene scene;
    addExplicitPanel(scene, 0, 0, 96, 80, 0);
    const PixelExpectations e = expectPixels(96, 80, scene.triangles, 16, SamplePrecision{});
    // Face tiles: 3 x 2 over y in [16, 80); +X at bottom left, -Y at top right... by face index.
    const PixelExpect& center = e.at(16, 16 + 16);  // middle of the +X tile
    ASSERT_TRUE(center.covered);
    EXPECT_EQ(center.group, PosX);
    EXPECT_EQ(center.tableFace, PosX);
    EXPECT_FALSE(center.tie);
    // The tile's left edge: sc = -reach, so the neighbour whose axis is -sc = +rz wins.
    EXPECT_EQ(e.at(0, 32).tableFace, PosZ);
    // Every pixel is covered and none may be empty: the tiles tile the panel on whole pixels.
    for (const auto& px : e.pixels) {
        EXPECT_TRUE(px.covered);
        EXPECT_FALSE(px.mayBeEmpty);
    }
    // The tie strip: constant directions, always ties.
    EXPECT_TRUE(e.at(1, 1).tie);
    EXPECT_EQ(e.at(1, 1).group, kTieGroupBase);
}

TEST(PixelExpectations, InterpolationIsBarycentricAtPixelCenters) {
    const CubeTriangle t{{{{{0, 0}, {1, 0, 0}}, {{8, 0}, {1, 0.8, 0}}, {{0, 8}, {1, 0, 0.8}}}}};
    const PixelExpectations e = expectPixels(8, 8, std::span(&t, 1), 16, SamplePrecision{});
    ASSERT_TRUE(e.at(2, 3).covered);
    const CubeSample p = e.sample(2, 3);
    EXPECT_NEAR(p.direction.y, 0.1 * 2.5, 1e-12);
    EXPECT_NEAR(p.direction.z, 0.1 * 3.5, 1e-12);
    EXPECT_FALSE(e.at(7, 7).covered);
    // On the hypotenuse's outer edge, coverage is up to the snapping.
    EXPECT_TRUE(e.at(3, 4).mayBeEmpty || !e.at(3, 4).covered);
}

}  // namespace
}  // namespace glassay::reference::cubemap
