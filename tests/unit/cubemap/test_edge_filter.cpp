// LINEAR at cube face edges: the intervals of each wrap mode, the seamless zones, and the
// perspective-correct interpolation of the pixel expectations.
#include <gtest/gtest.h>

#include <set>

#include "reference/cubemap/edge_filter.hpp"
#include "reference/cubemap/explicit_scene.hpp"
#include "reference/cubemap/face_selection.hpp"
#include "reference/cubemap/perspective_scene.hpp"

namespace glassay::reference::cubemap {
namespace {

// A pixel whose direction is known to within 1e-9: the sample position is all but exact.
CubeSample pixelAt(const glm::dvec3& d) {
    return {d, glm::dvec3(1e-9)};
}

// +Z with sc = rx: s = (rx + 1) / 2. rx = -0.9 -> s = 0.05 -> u = 0.05 * 8 - 0.5 = -0.1: texel
// 0 weighs 0.9, the one beyond the edge 0.1 (row j = 3.5 +- 0: t = 0.5 -> v = 3.5).
const glm::dvec3 kNearLeftEdge(-0.9, 0, 1);

TEST(EdgeFilter, ClampToEdgeUsesTheEdgeTexelOnly) {
    const CubeImages img = rampCube(8);
    const ColorInterval c = linearWithoutSeamless(img, CubeWrap::ClampToEdge, kRampBorder,
                                                  pixelAt(kNearLeftEdge), 0, 0);
    EXPECT_NEAR(c.lo[0], 20, 1e-4);
    EXPECT_NEAR(c.hi[0], 20, 1e-4);
    EXPECT_NEAR(c.lo[2], 20 + 40 * PosZ, 1e-4);
}

TEST(EdgeFilter, RepeatBlendsTheFacesOtherEdge) {
    const CubeImages img = rampCube(8);
    const ColorInterval c =
        linearWithoutSeamless(img, CubeWrap::Repeat, kRampBorder, pixelAt(kNearLeftEdge), 0, 0);
    EXPECT_NEAR(c.lo[0], 0.9 * 20 + 0.1 * 230, 1e-4);
    EXPECT_NEAR(c.hi[2], 20 + 40 * PosZ, 1e-4);  // still the same face
}

TEST(EdgeFilter, ClampAndClampToBorderBlendTheBorderColor) {
    const CubeImages img = rampCube(8);
    for (CubeWrap w : {CubeWrap::Clamp, CubeWrap::ClampToBorder}) {
        const ColorInterval c =
            linearWithoutSeamless(img, w, kRampBorder, pixelAt(kNearLeftEdge), 0, 0);
        EXPECT_NEAR(c.lo[0], 0.9 * 20 + 0.1 * kRampBorder[0], 1e-4) << wrapName(w);
        EXPECT_NEAR(c.lo[3], 0.9 * 255 + 0.1 * kRampBorder[3], 1e-4) << wrapName(w);
    }
}

TEST(EdgeFilter, MirroredRepeatMirrorsOntoTheEdgeTexel) {
    const CubeImages img = rampCube(8);
    const ColorInterval c = linearWithoutSeamless(img, CubeWrap::MirroredRepeat, kRampBorder,
                                                  pixelAt(kNearLeftEdge), 0, 0);
    EXPECT_NEAR(c.hi[0], 20, 1e-4);
}

TEST(EdgeFilter, WeightSlackWidensTheInterval) {
    const CubeImages img = rampCube(8);
    const ColorInterval c = linearWithoutSeamless(img, CubeWrap::Repeat, kRampBorder,
                                                  pixelAt(kNearLeftEdge), 0, 1.0 / 256);
    EXPECT_NEAR(c.hi[0] - c.lo[0], 2.0 / 256 * 210, 1e-4);
}

TEST(EdgeFilter, ATieJoinsTheIntervalsOfBothFaces) {
    const CubeImages img = rampCube(8);
    const ColorInterval c =
        linearWithoutSeamless(img, CubeWrap::ClampToEdge, kRampBorder, pixelAt({1, 1, 0.2}), 0, 0);
    EXPECT_NEAR(c.lo[2], 20 + 40 * PosX, 1e-4);
    EXPECT_NEAR(c.hi[2], 20 + 40 * PosY, 1e-4);
}

TEST(SeamlessZones, EdgeTexelsOfNeighbouringFacesShareAZone) {
    // The +X/+Z edge: +X at s = 0 (sc = -rz = -1 -> rz = +1) and +Z at s = 1 (sc = rx = +1).
    EXPECT_EQ(zoneOf(PosX, 0, 4, 8), zoneOf(PosZ, 7, 4, 8));
    EXPECT_NE(zoneOf(PosX, 0, 4, 8), zoneOf(PosX, 7, 4, 8));
    // The corner +X +Y +Z on all three faces.
    const int corner = zoneOf(PosX, 0, 0, 8);  // +X: tc = -ry -> t = 0 at ry = +1
    EXPECT_EQ(corner, zoneOf(PosZ, 7, 0, 8));
    EXPECT_EQ(corner, zoneOf(PosY, 7, 7, 8));
    // 6 faces, 12 edges, 8 corners.
    std::set<int> zones;
    for (int f = 0; f < 6; ++f)
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 8; ++i) zones.insert(zoneOf(f, i, j, 8));
    EXPECT_EQ(zones.size(), 26u);
}

TEST(SeamlessZones, AFootprintAcrossASeamIsChecked) {
    const CubeImages z = zoneCube(8);
    const SeamlessExpect e = linearSeamless(z, pixelAt(kNearLeftEdge), 0, 1.0 / 256);
    EXPECT_TRUE(e.checked);
    EXPECT_TRUE(e.crossesEdge);
    EXPECT_FALSE(e.crossesCorner);
    EXPECT_EQ(e.color, z.at(PosZ, 0, 3));
    const SeamlessExpect c = linearSeamless(z, pixelAt({1, 1, 1}), 1e-5, 1.0 / 256);
    EXPECT_TRUE(c.checked);
    EXPECT_TRUE(c.crossesCorner);
    // Between band and interior the footprint mixes zones: nothing is required.
    EXPECT_FALSE(linearSeamless(z, pixelAt({-0.5, 0, 1}), 0, 1.0 / 256).checked);
}

TEST(Perspective, PixelsInterpolateWithClipW) {
    // One triangle whose top vertex is 4 times farther: at the window midpoint of an edge the
    // perspective-correct value lies at 1/5 of the way, not 1/2.
    CubeTriangle t;
    t.v[0] = {{0, 0}, {1, 0, 0}, 1};
    t.v[1] = {{64, 0}, {1, 0, 0}, 1};
    t.v[2] = {{0, 64}, {1, 1, 0}, 4};
    const PixelExpectations px = expectPixels(64, 64, std::span(&t, 1), 16, SamplePrecision{});
    ASSERT_TRUE(px.at(0, 31).covered);
    const CubeSample p = px.sample(0, 31);  // y = 31.5, b = 31.5 / 64
    const double b = 31.5 / 64, a = 1 - b - 0.5 / 64;
    const double expected = (b / 4) / (a + 0.5 / 64 + b / 4);
    EXPECT_NEAR(p.direction.y, expected, 1e-9);
}

TEST(Perspective, EachPixelsAllowedTexelsComeFromItsOwnGradient) {
    // Under perspective the plane's gradient is only the triangle's mean: where the drawing is
    // compressed (far away) the local one is larger. Every pixel's allowed set must be the one of
    // its own bound, which is also what sample() reports for the messages.
    const PerspectiveScene s = perspectiveScene(128, 128);
    const SamplePrecision precision;
    const PixelExpectations px = expectPixels(128, 128, s.triangles, 16, precision);
    int wider = 0, narrower = 0, checked = 0;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) {
            const PixelExpect& p = px.at(x, y);
            if (!p.covered) continue;
            const CubeSample sample = px.sample(x, y);
            std::vector<TexelRange> own;
            appendAllowedSamples(sample.direction, sample.eps, px.size(p), precision.relative, own);
            const auto allowed = px.allowed(p).faces;
            ASSERT_EQ(allowed.size(), own.size()) << x << "," << y;
            for (size_t k = 0; k < own.size(); ++k) {
                EXPECT_EQ(allowed[k].face, own[k].face);
                EXPECT_EQ(allowed[k].iMin, own[k].iMin);
                EXPECT_EQ(allowed[k].iMax, own[k].iMax);
                EXPECT_EQ(allowed[k].jMin, own[k].jMin);
                EXPECT_EQ(allowed[k].jMax, own[k].jMax);
            }
            const glm::dvec3 plane = px.setups[size_t(p.triangle)].eps;
            const int axis = faceRow(p.tableFace).scAxis;
            wider += sample.eps[axis] > plane[axis];
            narrower += sample.eps[axis] < plane[axis];
            ++checked;
        }
    EXPECT_GT(checked, 1500);  // the floor covers about an eighth of the window
    // The far part of the floor needs more than the mean, the near part less.
    EXPECT_GT(wider, 0);
    EXPECT_GT(narrower, 0);
}

TEST(Perspective, TheSceneRecedesAndCoversEveryFace) {
    const PerspectiveScene s = perspectiveScene(256, 256);
    ASSERT_EQ(s.triangles.size(), 12u);
    EXPECT_EQ(s.eyePositions.size(), 36u);
    double minW = 1e9, maxW = 0;
    for (const auto& t : s.triangles)
        for (const auto& v : t.v) minW = std::min(minW, v.w), maxW = std::max(maxW, v.w);
    // The floor runs from 2 to 9 units away; the tiles leave small gaps at its ends.
    EXPECT_GT(minW, 2);
    EXPECT_LT(minW, 2.5);
    EXPECT_GT(maxW, 8.5);
    EXPECT_LT(maxW, 9);
}

}  // namespace
}  // namespace glassay::reference::cubemap
