// The fast paths of the per-pixel expectation against the straightforward definitions they
// replace: they must agree to the bit, since verdicts print the bounds and exact values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "random_chain.hpp"
#include "reference/dot3/expectation.hpp"
#include "reference/dot3/precision.hpp"
#include "reference/dot3/raster.hpp"

namespace glassay::reference::dot3 {
namespace {

// exactChain's definition: the interval chain on midpoints, unrounded.
std::array<double, 4> exactByIntervals(const std::vector<Stage>& stages, const Fragment& fragment,
                                       const Freedom& freedom) {
    Fragment f = fragment;
    auto mid = [](ColorInterval& col) {
        for (auto& c : col) c = Interval::exact(0.5 * (c.lo + c.hi));
    };
    mid(f.primary);
    for (auto& t : f.textures) mid(t);
    Freedom exact = freedom;
    exact.roundSteps = false;
    std::vector<Stage> s = stages;
    for (auto& st : s) mid(st.constant);
    const ColorInterval r = evaluateChain(s, f, exact);
    return {r[0].lo, r[1].lo, r[2].lo, r[3].lo};
}

using random_inputs::Random;

TEST(Expectation, ExactChainAgreesWithTheIntervalChainToTheBit) {
    Random r;
    for (int n = 0; n < 20000; ++n) {
        std::vector<Stage> stages;
        for (int u = 0; u < 1 + r.upTo(3); ++u) stages.push_back(r.stage());
        Fragment f;
        for (auto& t : f.textures) t = r.color();
        f.primary = r.color();
        Freedom freedom;
        freedom.extDot3RgbScalesAlpha = r.upTo(2) != 0;
        const auto fast = exactChain(stages, f, freedom);
        const auto slow = exactByIntervals(stages, f, freedom);
        ASSERT_EQ(std::memcmp(fast.data(), slow.data(), sizeof(fast)), 0) << n;
    }
}

TEST(Expectation, ChainInTwoStepsIsTheChain) {
    Random r;
    for (int n = 0; n < 5000; ++n) {
        const std::vector<Stage> stages = {r.stage(), r.stage()};
        Fragment f;
        for (auto& t : f.textures) t = r.color();
        f.primary = r.color();
        Fragment rounded = f;
        rounded.primary = chainPrimary(f.primary, {});
        const ColorInterval a = evaluateChain(stages, f, {});
        const ColorInterval b = evaluateChainFromRounded(stages, rounded, {});
        ASSERT_EQ(std::memcmp(&a, &b, sizeof(a)), 0) << n;
    }
}

// MODULATE's range from its four distinct corners is the eight-corner enumeration's.
TEST(Expectation, ModulateRangeIsTheCornerEnumeration) {
    Random r;
    for (int n = 0; n < 20000; ++n) {
        Stage s;
        s.rgb = s.alpha = Function::Modulate;
        s.rgbArgs[0] = s.alphaArgs[0] = {Source::Texture, Operand::SrcAlpha};
        s.rgbArgs[1] = s.alphaArgs[1] = {Source::Previous, Operand::SrcAlpha};
        s.rgbArgs[2] = s.alphaArgs[2] = {Source::Constant, Operand::SrcAlpha};
        if (r.upTo(2)) s.rgbArgs[0].operand = s.alphaArgs[0].operand = Operand::OneMinusSrcAlpha;
        Fragment f;
        f.textures[0] = r.color();
        s.constant = r.color();
        const ColorInterval previous = r.color();
        // Signed zeros too: -0.0 and 0.0 compare equal, so which one is kept shows the order.
        if (r.upTo(4) == 0) f.textures[0][3] = {r.upTo(2) ? -0.0 : 0.0, 0.0};
        const ColorInterval out = evaluateStage(s, 0, f, previous, {});
        const Interval a0 = s.rgbArgs[0].operand == Operand::SrcAlpha
                                ? f.textures[0][3]
                                : Interval{1.0 - f.textures[0][3].hi, 1.0 - f.textures[0][3].lo};
        const Interval a1 = previous[3], a2 = s.constant[3];
        double lo = 1e300, hi = -1e300;
        for (double x : {a0.lo, a0.hi})
            for (double y : {a1.lo, a1.hi})
                for (double z : {a2.lo, a2.hi}) {
                    (void)z;
                    lo = std::min(lo, x * y);
                    hi = std::max(hi, x * y);
                }
        const Interval want = clamp01(Interval{lo, hi} * 1.0);
        for (int c = 0; c < 4; ++c)
            ASSERT_EQ(std::memcmp(&out[c], &want, sizeof want), 0) << n << " " << c;
    }
}

// The expectation pixel by pixel, without reusing neighbours' results.
core::ByteBounds expectEachPixel(int width, int height, const PixelSetupFn& setup,
                                 const Freedom& freedom) {
    core::ByteBounds b(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const PixelSetup p = setup(x, y);
            if (!p.stages) {
                for (int c = 0; c < 4; ++c) {
                    b.lo.at(x, y, c) = 0;
                    b.hi.at(x, y, c) = kFinalSlackUnits;
                    b.exact.at(x, y, c) = 0;
                }
                continue;
            }
            const ColorInterval r = evaluateChain(*p.stages, p.fragment, freedom);
            const auto exact = exactByIntervals(*p.stages, p.fragment, freedom);
            for (int c = 0; c < 4; ++c) {
                const ByteRange range = allowedBytes(r[c]);
                b.lo.at(x, y, c) = static_cast<std::uint8_t>(p.mayKeepClear ? 0 : range.lo);
                b.hi.at(x, y, c) = static_cast<std::uint8_t>(range.hi);
                b.exact.at(x, y, c) = static_cast<float>(exact[c] * 255.0);
            }
        }
    return b;
}

TEST(Expectation, NeighboursResultsAreReusedExactly) {
    Random r;
    const std::vector<Stage> a = {r.stage(), r.stage()}, b = {r.stage()};
    // Blocks of equal texels, a primary color that is sometimes exact and sometimes
    // interpolated, two chains and empty pixels.
    std::vector<ColorInterval> texels;
    for (int i = 0; i < 64; ++i) texels.push_back(r.color());
    const PixelSetupFn setup = [&](int x, int y) {
        PixelSetup p;
        if ((x + y) % 17 == 0) return p;
        p.stages = y < 20 ? &a : &b;
        p.fragment.textures[0] = texels[(x / 4 + 8 * (y / 4)) % 64];
        p.fragment.textures[1] = texels[(x / 3) % 64];
        p.fragment.primary =
            x < 16 ? bytesColor(255, 128, 0, 255)
                   : ColorInterval{Interval{x / 40.0, x / 40.0 + 8e-5}, Interval{0.5, 0.5},
                                   Interval{y / 40.0, y / 40.0}, Interval{0.2, 0.2001}};
        p.mayKeepClear = x == 5;
        return p;
    };
    for (bool round : {true, false}) {
        Freedom freedom;
        freedom.roundSteps = round;
        const auto fast = expectChain(32, 40, setup, freedom);
        const auto slow = expectEachPixel(32, 40, setup, freedom);
        EXPECT_EQ(fast.lo.data, slow.lo.data);
        EXPECT_EQ(fast.hi.data, slow.hi.data);
        ASSERT_EQ(fast.exact.data.size(), slow.exact.data.size());
        EXPECT_EQ(std::memcmp(fast.exact.data.data(), slow.exact.data.data(),
                              fast.exact.data.size() * sizeof(float)),
                  0);
    }
}

void expectSameLocations(const Mesh& m, int x0, int y0, int w, int h) {
    const MeshIndex index(m, x0, y0, w, h);
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) {
            const auto slow = locateAll(m, x, y);
            const auto fast = index.all(x, y);
            ASSERT_EQ(slow.size(), fast.size()) << x << "," << y;
            for (std::size_t i = 0; i < slow.size(); ++i) {
                EXPECT_EQ(slow[i].triangle, fast[i].triangle);
                for (auto field : {&Barycentric::a, &Barycentric::b, &Barycentric::c})
                    EXPECT_EQ(std::memcmp(&(slow[i].*field), &(fast[i].*field), sizeof(double)), 0);
            }
            EXPECT_EQ(onOuterEdge(m, x, y), index.onOuterEdge(x, y));
        }
}

TEST(Expectation, MeshIndexLocatesLikeLocateAll) {
    // Shared diagonals through pixel centers, a mesh reaching past the rectangle, a fan.
    expectSameLocations(gridMesh(0, 0, 64, 64, 8, std::vector<std::array<int, 4>>(81)), 0, 0, 64,
                        64);
    expectSameLocations(gridMesh(-10, 5, 50, 40, 3, std::vector<std::array<int, 4>>(16)), 0, 0, 30,
                        30);
    Mesh fan;
    fan.positions = {{20.5, 2}, {2, 10.5}, {8, 30}, {33.3, 31}, {39, 9.5}};
    fan.colors = std::vector<std::array<int, 4>>(5);
    fan.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
    expectSameLocations(fan, 0, 0, 40, 40);
    expectSameLocations(fan, 10, 10, 7, 9);
    EXPECT_THROW(MeshIndex(fan, 0, 0, 4, 4).all(4, 0), std::out_of_range);
}

// nearestTexels as it was first written: the candidates, clamped, sorted, unique. A refactoring
// guard, not a spec oracle: Raster.NearestTexelsNearABoundaryAreBothPossible checks hand-computed
// texels of glspec21 3.8.8 (NEAREST, CLAMP_TO_EDGE).
std::vector<int> nearestTexelsByCandidates(double s, int size) {
    const double t = s * size;
    const int i = static_cast<int>(std::floor(t));
    std::vector<int> out = {i};
    if (t - i < kTexelTolerance) out.push_back(i - 1);
    if (i + 1 - t < kTexelTolerance) out.push_back(i + 1);
    for (int& k : out) k = std::clamp(k, 0, size - 1);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

TEST(Expectation, RefactoringGuardNearestTexelsEqualsItsFirstVersion) {
    for (int size : {1, 2, 16, 64})
        for (int k = -300; k <= 1300; ++k)
            for (double d : {0.0, 1e-7, -1e-7, 2e-5, -2e-5, 0.37}) {
                const double s = k / 1000.0 + d / size;
                EXPECT_EQ(nearestTexels(s, size), nearestTexelsByCandidates(s, size)) << s;
            }
}

}  // namespace
}  // namespace glassay::reference::dot3

namespace glassay::reference::dot3 {
namespace {

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(Expectation, ByteTableIsTheDivision) {
    for (int k = 0; k < 256; ++k) {
        const double a = byteOverFull(k), b = k / 255.0;
        EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << k;
    }
    const double a = byteOverFull(-0.0), b = -0.0 / 255.0;
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0);
}

TEST(Expectation, ExactRoundingMatchesTheLibrary) {
    std::mt19937 gen(99);
    std::uniform_real_distribution<double> d(-600, 600);
    std::vector<double> xs = {
        0.0,   -0.0,  0.5,  -0.5,  1.5,   -1.5,  2.5, 0.49999999999999994, -0.49999999999999994,
        254.5, 255.0, 1e-6, -1e-6, 1e300, -1e300};
    for (int k = -1000; k <= 1000; ++k) xs.push_back(k / 4.0);
    for (int n = 0; n < 100000; ++n) xs.push_back(d(gen));
    for (double x : xs) {
        EXPECT_TRUE(sameBits(exactRounding::floor(x), std::floor(x))) << x;
        EXPECT_TRUE(sameBits(exactRounding::ceil(x), std::ceil(x))) << x;
        if (std::abs(x) < 1e18) {
            EXPECT_EQ(exactRounding::lround(x), std::lround(x)) << x;
        }
    }
}

}  // namespace
}  // namespace glassay::reference::dot3
