#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "reference/dot3/cube_map.hpp"
#include "reference/dot3/normal_map.hpp"

namespace glassay::reference::dot3 {
namespace {

std::array<Interval, 3> box(glm::dvec3 v, double e = 1e-6) {
    return {Interval{v.x - e, v.x + e}, Interval{v.y - e, v.y + e}, Interval{v.z - e, v.z + e}};
}

TEST(CubeMap, FaceDirectionsFollowTable319) {
    // The face centers point along their axes; s grows along the table's sc.
    EXPECT_EQ(cubeDirection(0, 0.5, 0.5), glm::dvec3(1, 0, 0));
    EXPECT_EQ(cubeDirection(5, 0.5, 0.5), glm::dvec3(0, 0, -1));
    EXPECT_EQ(cubeDirection(0, 1.0, 0.5), glm::dvec3(1, 0, -1));  // +X: sc = -rz
    EXPECT_EQ(cubeDirection(2, 0.5, 1.0), glm::dvec3(0, 1, 1));   // +Y: tc = +rz
    EXPECT_EQ(cubeDirection(4, 0.5, 1.0), glm::dvec3(0, -1, 1));  // +Z: tc = -ry
}

TEST(CubeMap, TexelsHoldNormalizedDirections) {
    const CubeMap m = normalizationCubeMap(8);
    for (int f = 0; f < 6; ++f) {
        const auto& img = m.faces[f];
        const glm::dvec3 d = decodeVector(img.at(3, 5, 0), img.at(3, 5, 1), img.at(3, 5, 2));
        EXPECT_NEAR(glm::length(d), 1.0, 0.01) << f;
        const glm::dvec3 want = glm::normalize(cubeDirection(f, 3.5 / 8, 5.5 / 8));
        EXPECT_NEAR(glm::dot(d, want), 1.0, 1e-3) << f;
    }
}

TEST(CubeMap, NearestReturnsTheTexelAroundTheDirection) {
    const CubeMap m = normalizationCubeMap(16);
    // A shortened vector (length 0.3) still selects the texel of its direction.
    const glm::dvec3 dir = glm::normalize(cubeDirection(3, 9.5 / 16, 2.5 / 16));
    const ColorInterval c = cubeNearest(m, box(0.3 * dir));
    for (int ch = 0; ch < 3; ++ch) {
        EXPECT_DOUBLE_EQ(c[ch].lo, c[ch].hi) << ch;
        EXPECT_DOUBLE_EQ(c[ch].lo * 255, m.faces[3].at(9, 2, ch)) << ch;
    }
}

TEST(CubeMap, AtATieBothFacesAreAllowed) {
    const CubeMap m = normalizationCubeMap(16);
    // |x| == |z|: +X's edge texel and +Z's edge texel are both possible.
    const ColorInterval c = cubeNearest(m, box({0.7, 0.1, 0.7}));
    const auto& px = m.faces[0];
    const auto& pz = m.faces[4];
    const int xr = px.at(0, 6, 0), zr = pz.at(15, 6, 0);
    EXPECT_LE(c[0].lo * 255, std::min(xr, zr) + 1e-9);
    EXPECT_GE(c[0].hi * 255, std::max(xr, zr) - 1e-9);
}

}  // namespace
}  // namespace glassay::reference::dot3
