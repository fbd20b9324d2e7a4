// The sphere-map / cube-map comparison's formulas.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "reference/cubemap/env_compare.hpp"
#include "reference/cubemap/texgen_sphere.hpp"

namespace glassay::reference::cubemap {
namespace {

TEST(EnvCompare, SphereMapTexelDirectionsInvertTheFormula) {
    for (int j = 0; j < 64; j += 7)
        for (int i = 0; i < 64; i += 5) {
            const auto d = sphereMapTexelDirection(i, j, 64);
            if (!d) continue;
            int ii, jj;
            sphereMapTexel(*d, 64, ii, jj);
            EXPECT_EQ(ii, i);
            EXPECT_EQ(jj, j);
            EXPECT_NEAR(std::hypot(std::hypot(d->x, d->y), d->z), 1, 1e-12);
        }
}

TEST(EnvCompare, TheAreaSplitIsTheTalks) {
    const SphereMapAreas a = sphereMapAreas();
    EXPECT_NEAR(a.front, std::acos(-1.0) / 8, 1e-12);
    EXPECT_NEAR(a.back, a.front, 1e-12);
    EXPECT_NEAR(a.unused, 1 - std::acos(-1.0) / 4, 1e-12);
    const SphereMapTexelSplit t = sphereMapTexelSplit(64);
    EXPECT_NEAR(t.front, a.front, 0.01);
    EXPECT_NEAR(t.back, a.back, 0.01);
    EXPECT_NEAR(t.unused, a.unused, 0.01);
}

TEST(EnvCompare, TheSphereMapBlowsUpAtTheBackAndTheCubeMapDoesNot) {
    const auto sphere = lookupErrorByAngle(EnvTechnique::SphereMap, 64, 5, 5);
    const auto cube = lookupErrorByAngle(EnvTechnique::CubeMap, 26, 5, 5);
    ASSERT_EQ(sphere.size(), 37u);
    // In front a sphere-map texel spans about 4 / (64 cos(a/2)) radians, 1.8 degrees at a = 0;
    // toward the back cos(a/2) -> 0 and the rim's texels span tens of degrees.
    EXPECT_LT(sphere.front().max, 3);
    double sphereWorst = 0, cubeWorst = 0;
    for (const auto& e : sphere) sphereWorst = std::max(sphereWorst, e.max);
    for (const auto& e : cube) cubeWorst = std::max(cubeWorst, e.max);
    EXPECT_GT(sphereWorst, 15);
    EXPECT_LT(cubeWorst, 4);
    // Half a texel diagonal of a 26-texel face at its center: atan(sqrt(2) / 26) = 3.1 degrees.
    EXPECT_GT(cube.front().max, 1);
}

TEST(EnvCompare, ExactReflectionAtTheBubbleCenterPointsToTheViewer) {
    const auto r = exactReflection(0, 0, {0, 0, -3}, 1);
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->z, 1, 1e-12);
    EXPECT_FALSE(exactReflection(1.01, 0, {0, 0, -3}, 1));
    const auto rim = exactReflection(0.999, 0, {0, 0, -3}, 1);
    ASSERT_TRUE(rim);
    EXPECT_LT(rim->z, -0.8);
}

}  // namespace
}  // namespace glassay::reference::cubemap
