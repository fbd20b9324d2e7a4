#pragma once
// The level of detail of an affine plane-to-texture mapping: what orthographic views of a
// tilted, rotated plane produce. Its derivatives are the same at every pixel, so the bounds on
// lambda are exact and need no approximation of the implementation's derivative scheme.
#include <glm/glm.hpp>

namespace glassay::reference::aniso {

// u(x, y) = origin.x + x * dx.x + y * dy.x, v likewise; (u, v) in base-level texels, (x, y)
// window coordinates.
struct AffineMap {
    glm::dvec2 origin{0.0}, dx{1.0, 0.0}, dy{0.0, 1.0};
    glm::dvec2 at(double x, double y) const { return origin + x * dx + y * dy; }
};

// A footprint: the pixel's texels per pixel along its two axes (window x, window y), turned by
// `angleDeg` in texture space. Px = scaleX and Py = scaleY exactly
// (EXT_texture_filter_anisotropic 3.8.5).
AffineMap footprint(double scaleX, double scaleY, double angleDeg, glm::dvec2 origin);

struct LambdaRange {
    double lo = 0, hi = 0;
};

// [log2 max(mu, mv), log2(mu + mv)] (glspec21 3.8.8, the conditions on f), widened by `slack`
// on both sides for the precision of the implementation's log2.
LambdaRange lambdaRange(const AffineMap& m, double slack);

// The same freedom as glspec46.core 8.14.1 and es_spec_3.2 8.14.1 give it (condition 2 on f):
// max(|du/dx|, |du/dy|, |dv/dx|, |dv/dy|) <= f <= sqrt(2) max(|du/dx| + |dv/dx|, |du/dy| +
// |dv/dy|), widened by `slack`. The lower bound is glspec21's; the upper one can be wider.
LambdaRange lambdaRangeGl46(const AffineMap& m, double slack);

// Anisotropic: lambda' = log2(Pmax / N) with N = min(ceil(Pmax / Pmin), maxAniso).
double anisoRatio(const AffineMap& m);

// log2 evaluated to 8 fractional bits, the weight precision of texture_filter.hpp: what
// glspec21 2.1.1's "about 1 part in 10^5" comfortably grants.
constexpr double kLambdaStrict = 1.0 / 256;
// A sixteenth of a level: room for a fast log2 approximation (a linear mantissa, error up to
// 0.086 on rho squared, 0.043 on rho). The baselines use it so that they judge level selection
// and blending, not log2; aniso.baseline.lambda_precision judges log2 at kLambdaStrict.
constexpr double kLambdaApproximateLog2 = 1.0 / 16;

}  // namespace glassay::reference::aniso
