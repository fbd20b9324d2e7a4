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
#include "reference/dot3/interval.hpp"

namespace glassay::reference::dot3 {

inline constexpr double kInterpolationSlack = 4e-5;  // in [0, 1] units
inline constexpr double kGridTolerance = 1e-6;       // in 0..255 units
inline constexpr int kFinalSlackUnits = 1;

// Either 8-bit neighbour of any value in `v` (v in [0, 1]).
Interval roundToBytes(Interval v);

// The bytes [lo, hi] a conforming implementation may leave in the framebuffer for a final
// environment result `v` (already rounded by roundToBytes).
struct ByteRange {
    int lo = 0, hi = 255;
};
ByteRange allowedBytes(Interval v);

}  // namespace glassay::reference::dot3
