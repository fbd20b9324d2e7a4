#include <gtest/gtest.h>

#include <cmath>

#include "reference/aniso/lod.hpp"
#include "reference/aniso/texture_filter.hpp"

namespace glassay::reference::aniso {
namespace {

Sampling with(MinFilter f, int base = 0, int max = 1000) {
    Sampling s;
    s.minFilter = f;
    s.baseLevel = base;
    s.maxLevel = max;
    return s;
}

TEST(MipChain, LevelsHalveDownToOneTexel) {
    const MipChain c = randomMipChain(16, 1);
    ASSERT_EQ(c.levelCount(), 5);
    EXPECT_EQ(c.levels[4].width, 1);
    EXPECT_EQ(c.levels[2].width, 4);
}

TEST(Filter, BilinearAtATexelCentreIsThatTexel) {
    const MipChain c = randomMipChain(8, 2);
    const auto v = filterExact(c, with(MinFilter::Linear), 2.5 / 8, 5.5 / 8, 0);
    for (int ch = 0; ch < 4; ++ch) EXPECT_FLOAT_EQ(v[ch], c.levels[0].texel(2, 5, ch));
}

TEST(Filter, BilinearHalfwayAveragesAndWraps) {
    const MipChain c = randomMipChain(8, 3);
    // u = 0 lies halfway between texel 7 (wrapped) and texel 0 (REPEAT).
    const auto v = filterExact(c, with(MinFilter::Linear), 0.0, 3.5 / 8, 0);
    EXPECT_FLOAT_EQ(v[0], 0.5f * (c.levels[0].texel(7, 3, 0) + c.levels[0].texel(0, 3, 0)));
}

TEST(Filter, NearestMipmapLevelFollowsEquation327) {
    const MipChain c = levelColouredMipChain(16, 0, 10);
    auto levelAt = [&](double lambda, int base = 0, int max = 1000) {
        const auto v =
            filterExact(c, with(MinFilter::LinearMipmapNearest, base, max), 0.3, 0.3, lambda);
        return levelOfRed(static_cast<int>(std::lround(v[0])));
    };
    EXPECT_EQ(levelAt(0.49), 0);
    EXPECT_EQ(levelAt(0.51), 1);
    EXPECT_EQ(levelAt(1.49), 1);
    EXPECT_EQ(levelAt(1.51), 2);
    EXPECT_EQ(levelAt(9.0), 4);        // q = p = 4
    EXPECT_EQ(levelAt(0.2, 1), 1);     // the base level
    EXPECT_EQ(levelAt(5.0, 1, 2), 2);  // clamped to MAX_LEVEL
}

TEST(Filter, TrilinearBlendsTheTwoLevelsByFracLambda) {
    const MipChain c = levelColouredMipChain(16, 0, 10);
    const auto v = filterExact(c, with(MinFilter::LinearMipmapLinear), 0.3, 0.3, 1.25);
    EXPECT_NEAR(v[0], 0.75 * redOfLevel(1) + 0.25 * redOfLevel(2), 1e-4);
}

TEST(FilterRange, HoldsTheExactValueAnywhereInTheLambdaInterval) {
    const MipChain c = randomMipChain(32, 4);
    for (auto f : {MinFilter::Nearest, MinFilter::Linear, MinFilter::LinearMipmapNearest,
                   MinFilter::LinearMipmapLinear}) {
        for (int k = 0; k < 200; ++k) {
            const double s = 0.013 * k + 0.001, t = 0.007 * k + 0.2;
            const double lo = 0.05 * (k % 60), hi = lo + 0.4;
            const ValueRange r = filterRange(c, with(f), s, t, 0.01, lo, hi);
            for (double lam : {lo, (lo + hi) / 2, hi}) {
                const auto v = filterExact(c, with(f), s, t, lam);
                for (int ch = 0; ch < 4; ++ch) {
                    EXPECT_LE(r.lo[ch], v[ch] + 1e-3) << minFilterName(f) << " " << k;
                    EXPECT_GE(r.hi[ch], v[ch] - 1e-3) << minFilterName(f) << " " << k;
                }
            }
        }
    }
}

TEST(FilterRange, ExcludesTheNearestLevelWhereTheBlendIsPinned) {
    const MipChain c = levelColouredMipChain(32, 0, 10);
    // lambda in [1.4, 1.6]: the blend of levels 1 and 2 gives at least 40% of level 2.
    const ValueRange r = filterRange(c, with(MinFilter::LinearMipmapLinear), 0.3, 0.3, 0, 1.4, 1.6);
    EXPECT_GT(r.lo[0], redOfLevel(1) + 0.35 * (redOfLevel(2) - redOfLevel(1)));
    EXPECT_LT(r.hi[0], redOfLevel(2));
}

TEST(Lod, AxisAlignedFootprintPinsLambda) {
    const AffineMap m = footprint(1.0, 8.0, 0, {0, 0});
    const LambdaRange l = lambdaRange(m, 0);
    EXPECT_DOUBLE_EQ(l.lo, 3.0);
    EXPECT_DOUBLE_EQ(l.hi, std::log2(9.0));
    EXPECT_DOUBLE_EQ(anisoRatio(m), 8.0);
}

TEST(Lod, TurnedFootprintWidensTheInterval) {
    const AffineMap m = footprint(4.0, 4.0, 45, {0, 0});
    const LambdaRange l = lambdaRange(m, 0);
    EXPECT_NEAR(l.lo, std::log2(4.0 / std::sqrt(2.0)), 1e-12);
    EXPECT_NEAR(l.hi, std::log2(8.0 / std::sqrt(2.0)), 1e-12);
}

}  // namespace
}  // namespace glassay::reference::aniso
