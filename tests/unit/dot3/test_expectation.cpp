// The fast paths of the per-pixel expectation against the straightforward definitions they
// replace: they must agree to the bit, since verdicts print the bounds and exact values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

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

struct Random {
    std::mt19937 gen{1234};
    int upTo(int n) { return std::uniform_int_distribution<int>(0, n - 1)(gen); }
    double unit() { return std::uniform_real_distribution<double>(0, 1)(gen); }
    Interval interval() {
        if (upTo(3) == 0) return Interval::byte(upTo(256));
        const double a = unit(), w = upTo(2) ? 4e-5 : unit() * 0.1;
        return {a, std::min(1.0, a + w)};
    }
    ColorInterval color() { return {interval(), interval(), interval(), interval()}; }
    Stage stage(int unit) {
        Stage s;
        s.rgb = static_cast<Function>(upTo(8));
        s.alpha = static_cast<Function>(upTo(6));
        for (int i = 0; i < 3; ++i) {
            for (Argument* a : {&s.rgbArgs[i], &s.alphaArgs[i]}) {
                a->source = static_cast<Source>(upTo(5));
                a->unit = upTo(2);
                a->operand = static_cast<Operand>(a == &s.rgbArgs[i] ? upTo(4) : 2 + upTo(2));
            }
        }
        s.rgbScale = 1 << upTo(3);
        s.alphaScale = 1 << upTo(3);
        s.tokens = upTo(2) ? TokenSet::Arb : TokenSet::Ext;
        s.constant = upTo(4) ? bytesColor(upTo(256), upTo(256), upTo(256), upTo(256)) : color();
        (void)unit;
        return s;
    }
};

TEST(Expectation, ExactChainAgreesWithTheIntervalChainToTheBit) {
    Random r;
    for (int n = 0; n < 20000; ++n) {
        std::vector<Stage> stages;
        for (int u = 0; u < 1 + r.upTo(3); ++u) stages.push_back(r.stage(u));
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
        const std::vector<Stage> stages = {r.stage(0), r.stage(1)};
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

// The chain on plain numbers, written from glspec21 3.8.13 (tables 3.23-3.25) and the DOT3
// extensions independently of ChainPlan: the oracle the plan is checked against.
using Rgba = std::array<double, 4>;
struct PointFragment {
    std::array<Rgba, kMaxUnits> textures{};
    Rgba primary{};
    std::vector<Rgba> constants;  // per stage
};

Rgba chainBySpec(const std::vector<Stage>& stages, const PointFragment& f, const Freedom& freedom) {
    Rgba previous = f.primary;  // PREVIOUS on unit 0 is the primary color
    for (size_t u = 0; u < stages.size(); ++u) {
        const Stage& st = stages[u];
        auto source = [&](const Argument& a) -> const Rgba& {
            switch (a.source) {
                case Source::Texture:
                    return f.textures[u];
                case Source::TextureUnit:
                    return f.textures[size_t(a.unit)];
                case Source::Constant:
                    return f.constants[u];
                case Source::PrimaryColor:
                    return f.primary;
                case Source::Previous:
                    return previous;
            }
            return previous;
        };
        auto arg = [&](const Argument& a, int channel) {
            const Rgba& c = source(a);
            switch (a.operand) {
                case Operand::SrcColor:
                    return c[size_t(channel)];
                case Operand::OneMinusSrcColor:
                    return 1 - c[size_t(channel)];
                case Operand::SrcAlpha:
                    return c[3];
                case Operand::OneMinusSrcAlpha:
                    return 1 - c[3];
            }
            return 0.0;
        };
        auto apply = [](Function fn, double a0, double a1, double a2) {
            switch (fn) {
                case Function::Replace:
                    return a0;
                case Function::Modulate:
                    return a0 * a1;
                case Function::Add:
                    return a0 + a1;
                case Function::AddSigned:
                    return a0 + a1 - 0.5;
                case Function::Interpolate:
                    return a0 * a2 + a1 * (1 - a2);
                case Function::Subtract:
                    return a0 - a1;
                default:
                    return 0.0;
            }
        };
        Rgba out{};
        const bool dot3 = st.rgb == Function::Dot3Rgb || st.rgb == Function::Dot3Rgba;
        double dot = 0;
        for (int c = 0; c < 3; ++c)
            dot += (arg(st.rgbArgs[0], c) - 0.5) * (arg(st.rgbArgs[1], c) - 0.5);
        dot *= 4;
        for (int c = 0; c < 3; ++c)
            out[size_t(c)] = dot3 ? dot
                                  : apply(st.rgb, arg(st.rgbArgs[0], c), arg(st.rgbArgs[1], c),
                                          arg(st.rgbArgs[2], c));
        out[3] = st.rgb == Function::Dot3Rgba
                     ? dot
                     : apply(st.alpha, arg(st.alphaArgs[0], 3), arg(st.alphaArgs[1], 3),
                             arg(st.alphaArgs[2], 3));
        // The scales apply to both results (ARB_texture_env_combine), except that
        // EXT_texture_env_dot3 does not multiply the dot product; DOT3_RGB_EXT's alpha, from
        // COMBINE_ALPHA, per the freedom.
        double rgbScale = st.rgbScale, alphaScale = st.alphaScale;
        if (dot3 && st.tokens == TokenSet::Ext) {
            rgbScale = 1;
            if (st.rgb == Function::Dot3Rgba || !freedom.extDot3RgbScalesAlpha) alphaScale = 1;
        }
        for (int c = 0; c < 4; ++c)
            out[size_t(c)] = std::clamp(out[size_t(c)] * (c < 3 ? rgbScale : alphaScale), 0.0, 1.0);
        previous = out;
    }
    return previous;
}

struct RandomChain {
    std::vector<Stage> stages;
    Fragment fragment;
    Freedom freedom;
};
RandomChain randomChain(Random& r) {
    RandomChain c;
    for (int u = 0; u < 1 + r.upTo(4); ++u) {
        c.stages.push_back(r.stage(u));
        for (Argument* a : {&c.stages.back().rgbArgs[0], &c.stages.back().alphaArgs[2]})
            a->unit = r.upTo(kMaxUnits);  // crossbar reads of every unit
    }
    for (auto& t : c.fragment.textures) t = r.color();
    c.fragment.primary = r.color();
    c.freedom.extDot3RgbScalesAlpha = r.upTo(2) != 0;
    return c;
}

// A point of the inputs' box: pick(i) chooses within interval i.
template <class Pick>
PointFragment pointOf(const RandomChain& c, Pick pick) {
    PointFragment p;
    for (int u = 0; u < kMaxUnits; ++u)
        for (int k = 0; k < 4; ++k)
            p.textures[size_t(u)][size_t(k)] = pick(c.fragment.textures[u][k]);
    for (int k = 0; k < 4; ++k) p.primary[size_t(k)] = pick(c.fragment.primary[k]);
    for (const Stage& st : c.stages) {
        Rgba k{};
        for (int i = 0; i < 4; ++i) k[size_t(i)] = pick(st.constant[i]);
        p.constants.push_back(k);
    }
    return p;
}

TEST(Expectation, ChainPlansExactValueIsTheSpecsFormulas) {
    Random r;
    for (int n = 0; n < 20000; ++n) {
        const RandomChain c = randomChain(r);
        const ChainPlan plan(c.stages, c.freedom);
        const auto mid = [](Interval i) { return 0.5 * (i.lo + i.hi); };
        const Rgba want = chainBySpec(c.stages, pointOf(c, mid), c.freedom);
        const auto got = plan.exact(c.fragment);
        for (int k = 0; k < 4; ++k) ASSERT_NEAR(got[size_t(k)], want[size_t(k)], 1e-12) << n;
    }
}

TEST(Expectation, ChainPlansIntervalHoldsTheSpecsValueAtEveryPointOfItsInputs) {
    Random r;
    for (int n = 0; n < 5000; ++n) {
        RandomChain c = randomChain(r);
        c.freedom.roundSteps = false;  // unrounded: the interval must hold the formula itself
        const ChainPlan plan(c.stages, c.freedom);
        const ColorInterval range = plan.fromRounded(c.fragment);
        for (int p = 0; p < 16; ++p) {
            const auto pick = [&](Interval i) {
                // The ends as often as inside: the extremes of a product lie at corners.
                switch (r.upTo(3)) {
                    case 0:
                        return i.lo;
                    case 1:
                        return i.hi;
                    default:
                        return i.lo + (i.hi - i.lo) * r.unit();
                }
            };
            const Rgba v = chainBySpec(c.stages, pointOf(c, pick), c.freedom);
            for (int k = 0; k < 4; ++k) {
                ASSERT_GE(v[size_t(k)], range[k].lo - 1e-12) << n << " channel " << k;
                ASSERT_LE(v[size_t(k)], range[k].hi + 1e-12) << n << " channel " << k;
            }
        }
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
    const std::vector<Stage> a = {r.stage(0), r.stage(1)}, b = {r.stage(0)};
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

// nearestTexels as it was first written: the candidates, clamped, sorted, unique.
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

TEST(Expectation, NearestTexelRangeIsTheCandidateSet) {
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
