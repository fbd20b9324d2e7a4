#pragma once
// The DOT3 bump mapping of a fragment shader, as interval bounds from the precision rules of
// GLSL ES 3.20 4.7.1 (Range and Precision) and GLSL 4.60 4.7.1:
//
//   n = texel * 2.0 - 1.0         the normal map texel decoded
//   l = light vector              a uniform, an interpolated input, or a cube map texel decoded
//   d = clamp(dot(n, l), 0.0, 1.0)
//
// Every operation is taken to return its exact result on the (already bounded) operands with a
// relative error of at most one ULP of a format with `bits` bits of relative precision (4.7.1:
// a + b, a - b, a * b correctly rounded, conversions correctly rounded, the rounding mode may
// move a result by no more than one ULP; built-ins defined by an equation, dot() included,
// inherit the errors of that equation), plus an absolute error of the smallest normal magnitude
// (subnormal results may be flushed to zero). For mediump `bits` is what
// GetShaderPrecisionFormat reports (es_spec_3.2 7.12), no less than 4.7.1's minimum of 10; for
// highp and for desktop GLSL (4.60 4.7: precision qualifiers have no effect there) it is single
// precision's 23. The final value becomes an 8-bit UNORM as es_spec_3.2 / glspec46.core 2.3.5.2
// say: either of the two closest integers to d * 255.
#include <array>

#include "reference/dot3/interval.hpp"

namespace glassay::reference::dot3 {

struct ShaderPrecision {
    int bits = 23;              // relative precision 2^-bits
    double minMagnitude = 0.0;  // results below it may be flushed to zero

    static ShaderPrecision single() { return {23, 0x1p-126}; }
    // mediump with `bits` reported; 4.7.1's minimum magnitude range for mediump is 2^-14.
    static ShaderPrecision medium(int bits) { return {bits, 0x1p-14}; }
    double ulp() const { return 1.0 / static_cast<double>(1ULL << bits); }  // 2^-bits, bits < 64
};

inline double magnitude(Interval v) {
    return v.lo < 0 ? (v.hi > -v.lo ? v.hi : -v.lo) : v.hi;  // max(|lo|, |hi|) for lo <= hi
}

// `v` with the error of one operation (or conversion) at precision `p` added on both sides.
inline Interval rounded(Interval v, ShaderPrecision p) {
    const double e = magnitude(v) * p.ulp() + p.minMagnitude;
    return {v.lo - e, v.hi + e};
}

using Vec3Interval = std::array<Interval, 3>;

// texel * 2.0 - 1.0 for one 8-bit component: the UNORM conversion b / 255 (es_spec_3.2 2.3.5.1,
// equation 2.1), the multiplication and the subtraction, each rounded.
Interval decodedTexel(Interval texel, ShaderPrecision p);

// dot(a, b) = a.x * b.x + a.y * b.y + a.z * b.z in any order of evaluation, fused or not: the
// exact range over the boxes widened by 3 ULP of the largest sum of the products' magnitudes
// (the bound on three rounded operations along any evaluation order) and five flushes.
inline Interval dotProduct(const Vec3Interval& a, const Vec3Interval& b, ShaderPrecision p) {
    Interval sum = Interval::exact(0.0);
    double magnitudes = 0.0;
    for (int i = 0; i < 3; ++i) {
        const Interval product = a[i] * b[i];
        sum = sum + product;
        magnitudes += magnitude(product);
    }
    // Each partial sum and product is at most `magnitudes` in size, so each of the three
    // operations on the path to the result adds at most one ULP of it (to first order; the
    // second-order terms are covered by the factor (1 + 4u)).
    const double e = 3.0 * p.ulp() * magnitudes * (1.0 + 4.0 * p.ulp()) + 5.0 * p.minMagnitude;
    return {sum.lo - e, sum.hi + e};
}

// The bytes the framebuffer may hold for a final value in `v` (before the clamp to [0, 1]):
// floor(lo * 255) to ceil(hi * 255) after clamping, each conversion's two closest integers.
struct UnormBytes {
    int lo = 0, hi = 255;
};
UnormBytes unormBytes(Interval v);

// The whole chain for one pixel: the normal texel's bytes, the light vector as the shader holds
// it (already rounded), and the resulting d before the UNORM conversion.
Interval shaderDot3(const std::array<int, 3>& normalTexel, const Vec3Interval& light,
                    ShaderPrecision p);

// shaderDot3 with the decoded normal texel of every byte value worked out once: the per-pixel
// form (the same arithmetic, so the same intervals, to the bit).
class ShaderDot3 {
  public:
    explicit ShaderDot3(ShaderPrecision p);
    ShaderPrecision precision() const { return p_; }
    // decodedTexel of a texel that is one of the bytes in [lo, hi] (an interval of bytes / 255,
    // as cubeNearest gives it): the hull of the ends' decodings, which the decoding of every
    // byte between lies in (it increases with the byte by 2/255 while its error bound changes
    // by far less).
    Interval decodedByte(Interval texel) const {
        return {decoded_[byteOf(texel.lo)].lo, decoded_[byteOf(texel.hi)].hi};
    }
    Interval operator()(const std::array<int, 3>& normalTexel, const Vec3Interval& light) const {
        const Vec3Interval n = {decoded_[normalTexel[0]], decoded_[normalTexel[1]],
                                decoded_[normalTexel[2]]};
        return dotProduct(n, light, p_);
    }

  private:
    static int byteOf(double v) { return static_cast<int>(v * 255.0 + 0.5); }
    ShaderPrecision p_;
    std::array<Interval, 256> decoded_;
};

}  // namespace glassay::reference::dot3
