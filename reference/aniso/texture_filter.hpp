#pragma once
// The texture filters of glspec21 3.8.8 and 3.8.9, evaluated as intervals: every value a
// conforming implementation may return at one fragment, given the freedom the spec leaves it.
//
// The freedom, and the bounds used for it:
// - the level of detail: rho may be any f with max(mu, mv) <= f <= mu + mv (3.8.8, the
//   conditions after equation 3.22); the caller passes the resulting lambda interval.
// - the texture coordinates: the spec demands floating-point results accurate to about one part
//   in 10^5 (2.1.1); the caller passes that error in base-level texels.
// - filter weights (alpha, beta of 3.26 and frac(lambda) of the LINEAR_MIPMAP_LINEAR blend):
//   the spec writes them as reals and fixes no precision. glassay assumes 8 fractional bits,
//   the precision of the 8-bit texels being filtered (kWeightBits); a coarser weight would show
//   as banding finer filters cannot have.
// - the conversion of the result to the 8-bit framebuffer rounds to nearest (2.14.9).
#include <array>

#include "reference/aniso/mip_chain.hpp"

namespace glassay::reference::aniso {

constexpr int kWeightBits = 8;
constexpr double kWeightStep = 1.0 / (1 << kWeightBits);

enum class MinFilter { Nearest, Linear, LinearMipmapNearest, LinearMipmapLinear };

const char* minFilterName(MinFilter f);
bool mipmaps(MinFilter f);

// Per channel, the closed interval of real filter results in texel units (0..255).
struct ValueRange {
    std::array<float, 4> lo{}, hi{};
};

struct Sampling {
    MinFilter minFilter = MinFilter::Linear;  // the magnification filter is its non-mipmap form
    int baseLevel = 0, maxLevel = 1000;       // TEXTURE_BASE_LEVEL, TEXTURE_MAX_LEVEL
};

// The range at a fragment whose texture coordinate is (s, t) (REPEAT wrap), with a coordinate
// error of up to `coordError` base-level texels and a level of detail anywhere in
// [lambdaLo, lambdaHi].
ValueRange filterRange(const MipChain& tex, const Sampling& sampling, double s, double t,
                       double coordError, double lambdaLo, double lambdaHi);

// One exact evaluation (no freedom): the spec's filter at (s, t, lambda). For unit tests and
// for rendering the expectation's picture.
std::array<float, 4> filterExact(const MipChain& tex, const Sampling& sampling, double s, double t,
                                 double lambda);

}  // namespace glassay::reference::aniso
