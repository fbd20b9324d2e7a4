#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "reference/dot3/normal_map.hpp"
#include "reference/dot3/scene.hpp"
#include "reference/dot3/tangent_space.hpp"

namespace glassay::reference::dot3 {
namespace {

TEST(NormalMap, EncodingMapsMinusOneToZeroAndOneTo255) {
    EXPECT_EQ(encodeSigned(-1.0), 0);
    EXPECT_EQ(encodeSigned(1.0), 255);
    EXPECT_EQ(encodeSigned(0.0), 128);  // 127.5 rounds up
    EXPECT_NEAR(decodeSigned(255), 1.0, 1e-12);
}

TEST(NormalMap, AFlatHeightMapGivesThePlaneNormal) {
    const core::Image8 n = normalMapFromHeights(core::Image8(8, 8, 1, 90), 3.0);
    EXPECT_EQ(n.at(3, 3, 0), 128);
    EXPECT_EQ(n.at(3, 3, 1), 128);
    EXPECT_EQ(n.at(3, 3, 2), 255);
}

TEST(NormalMap, ASlopeTiltsTheNormalAgainstTheGradient) {
    core::Image8 h(8, 8, 1);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) h.at(x, y) = static_cast<std::uint8_t>(x * 30);
    const core::Image8 n = normalMapFromHeights(h, 0.1);
    const glm::dvec3 v = decodeVector(n.at(4, 4, 0), n.at(4, 4, 1), n.at(4, 4, 2));
    // dh/dx = 30/255 per texel, 8 texels per unit: slope 0.941, times the bumpiness 0.1; the
    // normal (-0.0941, 0, 1) normalized leans to -x.
    EXPECT_NEAR(v.x, -0.0937, 1.0 / 255);
    EXPECT_NEAR(v.y, 0.0, 0.01);
    EXPECT_NEAR(glm::length(v), 1.0, 0.02);
}

TEST(TangentSpace, TheQuaternionTakesTheFrameToTheAxes) {
    const BumpScene s = tiltedQuad();
    const glm::dvec3 n = s.toTangent * s.normal, t = s.toTangent * s.tangent;
    EXPECT_NEAR(n.z, 1.0, 1e-12);
    EXPECT_NEAR(t.x, 1.0, 1e-12);
    // A light straight above the center points along +Z in tangent space.
    const glm::dvec3 l = tangentSpaceLight(s.toTangent, s.center + 3.0 * s.normal, s.center);
    EXPECT_NEAR(l.z, 1.0, 1e-12);
    EXPECT_EQ(encodeLightColor(l)[2], 255);
}

}  // namespace
}  // namespace glassay::reference::dot3
