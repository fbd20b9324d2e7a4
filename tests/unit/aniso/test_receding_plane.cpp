#include <gtest/gtest.h>

#include <cmath>

#include "analysis/aniso/motion_quality.hpp"
#include "reference/aniso/receding_plane.hpp"

namespace glassay::reference::aniso {
namespace {

// The texture value at (u, v) by bilinear reconstruction of texel(i, j) = grating[i] + rows[j].
double texture(const GratingAndRows& t, double u, double v) {
    const auto lerp = [&](const std::vector<int>& a, double c) {
        const double s = c - 0.5, k = std::floor(s), f = s - k;
        const int n = static_cast<int>(a.size());
        const int i0 = ((static_cast<int>(k) % n) + n) % n, i1 = (i0 + 1) % n;
        return a[i0] + f * (a[i1] - a[i0]);
    };
    return lerp(t.grating, u) + lerp(t.rows, v);
}

TEST(RecedingPlane, TheRatioIsOneAtTheBottomCentreAndTheTopRatioAtTheTop) {
    const auto p = RecedingPlane::forFramebuffer(64, 48, 16, 4);
    EXPECT_NEAR(p.ratioAt(32, 0), 1.0, 1e-12);
    EXPECT_NEAR(p.ratioAt(32, 48), 16.0, 1e-9);
    EXPECT_NEAR(p.minorAt(32, 48), 4.0, 1e-9);
}

TEST(RecedingPlane, TheRatioIsThatOfTheMappingsDerivatives) {
    const auto p = RecedingPlane::forFramebuffer(64, 48, 16, 4);
    for (double x : {3.0, 30.0, 60.0})
        for (double y : {1.0, 20.0, 45.0}) {
            const double e = 1e-5;
            const glm::dvec2 dx = (p.at(x + e, y) - p.at(x - e, y)) / (2 * e);
            const glm::dvec2 dy = (p.at(x, y + e) - p.at(x, y - e)) / (2 * e);
            EXPECT_NEAR(glm::length(dx), p.minorAt(x, y), 1e-5 * p.minorAt(x, y));
            EXPECT_NEAR(glm::length(dy) / glm::length(dx), p.ratioAt(x, y), 1e-5 * p.ratioAt(x, y));
        }
}

TEST(RecedingPlane, TheHomogeneousFormDividesToTheMapping) {
    const auto p = RecedingPlane::forFramebuffer(64, 48, 16, 4);
    const glm::dvec3 h = p.homogeneous(10, 40, 0.5);
    const glm::dvec2 uv = p.at(10, 40, 0.5);
    EXPECT_NEAR(h.x / h.z, uv.x, 1e-9);
    EXPECT_NEAR(h.y / h.z, uv.y, 1e-9);
    EXPECT_NEAR(p.at(10, 40, 0.5).y - p.at(10, 40).y, 0.5, 1e-9);
}

TEST(GratingAndRows, TheRowsCancelFromLevelOneOn) {
    const auto t = gratingAndRows(32, 8, 64, 40);
    const MipChain c = mipChainOf(t);
    EXPECT_EQ(c.levels[0].texel(3, 0, 0), t.grating[3] + 40);
    EXPECT_EQ(c.levels[0].texel(3, 1, 0), t.grating[3] - 40);
    for (int l = 1; l < c.levelCount(); ++l)
        for (int i = 0; i < c.levels[l].width; ++i)
            for (int j = 1; j < c.levels[l].height; ++j)
                EXPECT_EQ(c.levels[l].texel(i, j, 0), c.levels[l].texel(i, 0, 0));
}

TEST(IdealOfPlane, MatchesDenseSupersamplingOfTheExactMapping) {
    const int w = 24, h = 20;
    const auto t = gratingAndRows(32, 8, 64, 40);
    const auto p = RecedingPlane::forFramebuffer(w, h, 16, 4);
    const auto ideal = idealOfPlane(t, p, w, h, 0.5);
    const int n = 96;  // samples per pixel axis: at most 1/24 texel apart at the top
    double worst = 0;
    for (int y = 0; y < h; y += 3)
        for (int x = 0; x < w; x += 5) {
            double sum = 0;
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    const glm::dvec2 uv = p.at(x + (i + 0.5) / n, y + (j + 0.5) / n, 0.5);
                    sum += texture(t, uv.x, uv.y);
                }
            worst = std::max(worst, std::abs(sum / (n * n) - ideal.at(x, y)));
        }
    EXPECT_LT(worst, 0.25);
}

TEST(MotionQuality, TheIdealItselfScoresPerfectly) {
    const int w = 32, h = 24;
    const auto t = gratingAndRows(64, 16, 64, 40);
    const auto p = RecedingPlane::forFramebuffer(w, h, 16, 4);
    std::vector<core::ImageF> ideals;
    std::vector<core::Image8> frames;
    for (double s : {0.0, 0.5, 1.0, 1.5}) {
        ideals.push_back(idealOfPlane(t, p, w, h, s));
        core::Image8 f(w, h, 4, 255);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                f.at(x, y, 0) = static_cast<std::uint8_t>(std::lround(ideals.back().at(x, y)));
        frames.push_back(f);
    }
    core::Image<int> band(w, h, 1, 0);
    const auto q = analysis::aniso::motionQuality(frames, ideals, band, 1)[0];
    EXPECT_EQ(q.pixels, static_cast<std::size_t>(w * h));
    EXPECT_LT(q.rmsError, 0.5);
    EXPECT_LT(q.aliasing, 0.5);
    EXPECT_LT(q.sparkle, 0.5);
    EXPECT_NEAR(q.sharpness, 1.0, 0.01);
}

TEST(MotionQuality, SeveralBandingsInOnePassScoreAsEachAlone) {
    const int w = 40, h = 30;
    const auto t = gratingAndRows(64, 16, 64, 40);
    const auto p = RecedingPlane::forFramebuffer(w, h, 16, 4);
    const auto ideals = idealsOfPlane(t, p, w, h, {0.0, 0.5, 1.0, 1.5});
    std::vector<core::Image8> frames;
    for (int f = 0; f < 4; ++f) {
        core::Image8 a(w, h, 4, 255);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                a.at(x, y, 0) = static_cast<std::uint8_t>(
                    std::lround(0.8 * ideals[f].at(x, y) + (x * 7 + y * 3 + f) % 5));
        frames.push_back(a);
    }
    core::Image<int> bands(w, h, 1, -1), pooled(w, h, 1, -1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (y > 2) bands.at(x, y) = (x + y) % 3;
            if (x % 4 != 0) pooled.at(x, y) = 0;
        }
    const auto both = analysis::aniso::motionQuality(frames, ideals, {{&bands, 3}, {&pooled, 1}});
    const auto alone = {analysis::aniso::motionQuality(frames, ideals, bands, 3),
                        analysis::aniso::motionQuality(frames, ideals, pooled, 1)};
    ASSERT_EQ(both.size(), 2u);
    std::size_t k = 0;
    for (const auto& one : alone) {
        ASSERT_EQ(both[k].size(), one.size());
        for (std::size_t b = 0; b < one.size(); ++b) {
            EXPECT_EQ(both[k][b].pixels, one[b].pixels);
            EXPECT_EQ(both[k][b].rmsError, one[b].rmsError);
            EXPECT_EQ(both[k][b].sharpness, one[b].sharpness);
            EXPECT_EQ(both[k][b].aliasing, one[b].aliasing);
            EXPECT_EQ(both[k][b].idealMoving, one[b].idealMoving);
            EXPECT_EQ(both[k][b].sparkle, one[b].sparkle);
        }
        ++k;
    }
}

TEST(MotionQuality, SeparatesBlurFromFlicker) {
    // Static part: half the ideal's modulation around 128; moving part: +-20 flipping with the
    // one-texel slide, where the ideal has none.
    const int w = 16, h = 8;
    std::vector<core::ImageF> ideals;
    std::vector<core::Image8> frames;
    const double flip[4] = {20, 0, -20, 0};
    for (int f = 0; f < 4; ++f) {
        core::ImageF i(w, h, 1, 0);
        core::Image8 a(w, h, 4, 255);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const double g = 64 * std::sin(2 * M_PI * x / 8);
                i.at(x, y) = static_cast<float>(128 + g);
                a.at(x, y, 0) = static_cast<std::uint8_t>(std::lround(128 + g / 2 + flip[f]));
            }
        ideals.push_back(i);
        frames.push_back(a);
    }
    core::Image<int> band(w, h, 1, 0);
    const auto q = analysis::aniso::motionQuality(frames, ideals, band, 1)[0];
    EXPECT_NEAR(q.sharpness, 0.5, 0.01);
    EXPECT_NEAR(q.aliasing, 20, 0.5);
    EXPECT_NEAR(q.sparkle, std::sqrt(200.0), 0.5);  // variance of {20, 0, -20, 0}
    EXPECT_LT(q.idealMoving, 1e-6);
}

}  // namespace
}  // namespace glassay::reference::aniso
