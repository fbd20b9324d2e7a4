// The shader DOT3 bounds (reference/dot3/shader_precision.hpp) against evaluations that round
// every operation to p bits, as a conforming implementation may: each such result lies within
// the bound, for float32 and for a 10-bit mediump, in every order of the dot product's sums;
// and the bound is tight enough to refuse a 6-bit evaluation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reference/dot3/normal_map.hpp"
#include "reference/dot3/shader_precision.hpp"

namespace glassay::reference::dot3 {
namespace {

// x rounded to `bits` bits of relative precision, toward zero or away from it (both are within
// one ULP, 4.7.1's limit on the rounding mode).
double roundTo(double x, int bits, bool up) {
    if (x == 0) return 0;
    const double e = std::ldexp(1.0, std::ilogb(x) - bits);
    const double t = x / e;
    return (up ? std::ceil(std::abs(t)) : std::floor(std::abs(t))) * e * (x < 0 ? -1 : 1);
}

struct Evaluation {
    int bits;
    std::mt19937* rng;
    double op(double x) const { return roundTo(x, bits, (*rng)() & 1); }
    double decode(int b) const { return op(op(op(b / 255.0) * 2.0) - 1.0); }
    double dot(const double n[3], const double l[3], int order) const {
        const double p[3] = {op(n[0] * l[0]), op(n[1] * l[1]), op(n[2] * l[2])};
        const int a = order % 3, b = (order + 1) % 3, c = (order + 2) % 3;
        return op(op(p[a] + p[b]) + p[c]);
    }
};

void expectWithin(int bits, ShaderPrecision p) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> byte(0, 255);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const Evaluation ev{bits, &rng};
    for (int i = 0; i < 20000; ++i) {
        const std::array<int, 3> t = {byte(rng), byte(rng), byte(rng)};
        Vec3Interval li;
        double n[3], l[3];
        for (int c = 0; c < 3; ++c) {
            l[c] = ev.op(unit(rng));
            li[c] = Interval::exact(l[c]);
            n[c] = ev.decode(t[c]);
        }
        const Interval d = shaderDot3(t, li, p);
        const double got = ev.dot(n, l, i % 3);
        EXPECT_TRUE(d.contains(got)) << got << " outside [" << d.lo << ", " << d.hi << "]";
    }
}

TEST(ShaderPrecision, SinglePrecisionEvaluationsLieWithinTheBound) {
    expectWithin(23, ShaderPrecision::single());
}

TEST(ShaderPrecision, MediumEvaluationsLieWithinTheBound) {
    expectWithin(10, ShaderPrecision::medium(10));
}

TEST(ShaderPrecision, SixBitsFallOutsideTheMediumBound) {
    // n = (0, 0, 1) from bytes (128, 128, 255), l = (0, 0, 0.99): 6 truncated bits give 0.96875.
    const Vec3Interval l = {Interval::exact(0), Interval::exact(0), Interval::exact(0.99)};
    const Interval d = shaderDot3({128, 128, 255}, l, ShaderPrecision::medium(10));
    const UnormBytes b = unormBytes(d);
    EXPECT_GT(b.lo, static_cast<int>(std::ceil(0.96875 * 255)) + 1);  // beyond the readback unit
}

TEST(ShaderPrecision, UnormBytesAreTheTwoClosestIntegers) {
    EXPECT_EQ(unormBytes(Interval::exact(0.5)).lo, 127);
    EXPECT_EQ(unormBytes(Interval::exact(0.5)).hi, 128);
    EXPECT_EQ(unormBytes(Interval::exact(1.0)).lo, 255);
    EXPECT_EQ(unormBytes(Interval::exact(-0.2)).hi, 0);
    EXPECT_EQ(unormBytes(Interval::exact(100 / 255.0)).lo, 100);
    EXPECT_EQ(unormBytes(Interval::exact(100 / 255.0)).hi, 100);
}

TEST(ShaderPrecision, ThePerPixelFormIsTheDefinitionToTheBit) {
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> byte(0, 255);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (const ShaderPrecision p : {ShaderPrecision::single(), ShaderPrecision::medium(10)}) {
        const ShaderDot3 fast(p);
        for (int i = 0; i < 2000; ++i) {
            const std::array<int, 3> t = {byte(rng), byte(rng), byte(rng)};
            Vec3Interval l;
            for (auto& c : l) {
                const double a = unit(rng), w = unit(rng) * 1e-3;
                c = {std::min(a, a + w), std::max(a, a + w)};
            }
            const Interval want = shaderDot3(t, l, p), got = fast(t, l);
            EXPECT_EQ(got.lo, want.lo);
            EXPECT_EQ(got.hi, want.hi);
        }
    }
}

// A cube map texel known only as a range of bytes decodes within the hull of its ends.
TEST(ShaderPrecision, ARangeOfBytesDecodesWithinTheHullOfItsEnds) {
    for (const ShaderPrecision p : {ShaderPrecision::single(), ShaderPrecision::medium(10)}) {
        const ShaderDot3 table(p);
        for (int a = 0; a < 256; a += 3)
            for (int b = a; b < 256 && b < a + 8; ++b) {
                const Interval hull = table.decodedByte({a / 255.0, b / 255.0});
                for (int c = a; c <= b; ++c) {
                    const Interval one = decodedTexel(Interval::byte(c), p);
                    EXPECT_LE(hull.lo, one.lo) << a << " " << b << " " << c;
                    EXPECT_GE(hull.hi, one.hi) << a << " " << b << " " << c;
                }
            }
    }
}

}  // namespace
}  // namespace glassay::reference::dot3
