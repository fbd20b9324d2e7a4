#pragma once
// How far a conforming result may lie from the exact value of the texture environment.
//
// Derivation, in 0..255 units (one unit = one step of the RGBA8 framebuffer):
// - Texel and vertex color bytes are exact: byte b means b/255 (glspec21 2.14.9; Color4ub must
//   convert exactly, ibid.; table 3.20 passes texel components through unchanged).
// - An interpolated color is computed from exact barycentric coordinates at the pixel center
//   (3.5.1, equation 3.8) in floating point accurate to about 1 part in 1e5 per operation (2.1.1);
//   kInterpolationSlack covers the few operations of a plane-equation evaluation.
// - The GL may hold colors at m bits with m no less than the framebuffer's 8 (2.14.9), and 3.8.13
//   fixes neither the precision nor the rounding of the environment's arithmetic. So the
//   interpolated primary color and each environment's result may each become either 8-bit
//   neighbour of their exact value (an exact 8-bit value stays itself: kGridTolerance only absorbs
//   the reference's own floating-point noise). Interval arithmetic carries these roundings
//   through the later stages, where DOT3's 4x and the scales amplify them.
// - The last environment's 8-bit result is what the framebuffer holds (2.14.9 converts to the
//   8-bit representation). On top of it one more unit either way is allowed: an 8-bit fixed-point
//   combiner may replace the division by 255 with a shift by 8 (and 1.0 by 256/256), which the GL
//   does not forbid and which moves a result by up to one unit past its neighbours; the same unit
//   absorbs a readback that is off by one (the harmless-readback-ulp fault).
#include <algorithm>
#include <array>
#include <cmath>

#include "reference/dot3/interval.hpp"

namespace glassay::reference::dot3 {

inline constexpr double kInterpolationSlack = 4e-5;  // in [0, 1] units
inline constexpr double kGridTolerance = 1e-6;       // in 0..255 units
inline constexpr int kFinalSlackUnits = 1;

// std::floor, std::ceil and std::lround to the bit (signed zeros included), without a libm
// call: the build targets baseline x86-64, which has no rounding instruction, and these run for
// every channel of every stage of every pixel. Outside +-2^52 they defer to the library.
namespace exactRounding {
inline double floor(double x) {
    if (!(std::abs(x) < 0x1p52)) return std::floor(x);
    double t = static_cast<double>(static_cast<long long>(x));
    if (t > x) t -= 1.0;
    return t == 0.0 ? std::copysign(0.0, x) : t;
}
inline double ceil(double x) {
    if (!(std::abs(x) < 0x1p52)) return std::ceil(x);
    double t = static_cast<double>(static_cast<long long>(x));
    if (t < x) t += 1.0;
    return t == 0.0 ? std::copysign(0.0, x) : t;
}
inline long lround(double x) {
    if (!(std::abs(x) < 0x1p52)) return std::lround(x);
    const long long t = static_cast<long long>(x);
    const double frac = x - static_cast<double>(t);  // exact
    return static_cast<long>(frac >= 0.5 ? t + 1 : (frac <= -0.5 ? t - 1 : t));
}
}  // namespace exactRounding

// k / 255.0 for the whole numbers k in [0, 255], the sign of a zero kept: a table lookup instead
// of a division on the dependency chain of every stage of every pixel.
inline double byteOverFull(double k) {
    static constexpr auto kTable = [] {
        std::array<double, 256> t{};
        for (int b = 0; b < 256; ++b) t[b] = b / 255.0;
        return t;
    }();
    return std::copysign(kTable[static_cast<int>(k)], k);
}

// Either 8-bit neighbour of any value in `v` (v in [0, 1]).
inline Interval roundToBytes(Interval v) {
    const double lo = exactRounding::floor(v.lo * 255.0 + kGridTolerance);
    const double hi = exactRounding::ceil(v.hi * 255.0 - kGridTolerance);
    return {byteOverFull(std::clamp(lo, 0.0, 255.0)), byteOverFull(std::clamp(hi, 0.0, 255.0))};
}

// The bytes [lo, hi] a conforming implementation may leave in the framebuffer for a final
// environment result `v` (already rounded by roundToBytes).
struct ByteRange {
    int lo = 0, hi = 255;
};
inline ByteRange allowedBytes(Interval v) {
    const int lo = static_cast<int>(exactRounding::lround(v.lo * 255.0)) - kFinalSlackUnits;
    const int hi = static_cast<int>(exactRounding::lround(v.hi * 255.0)) + kFinalSlackUnits;
    return {std::max(lo, 0), std::min(hi, 255)};
}

}  // namespace glassay::reference::dot3
