#pragma once
// The multi-pass shadowed image against its composite: ambient everywhere, plus the direct light
// (diffuse and specular) added with BlendFunc(ONE, ONE) only where the stencil is clear
// (glspec21 4.1.5 stencil test EQUAL 0, 4.1.8 blending, results clamped to [0, 1]).
#include "core/image.hpp"
#include "analysis/stencil/blend_compare.hpp"

namespace glassay::analysis::stencil {

// Bound in 8-bit units where the light was added: 1 for the conversion of the sum to fixed point
// (glspec21 2.14.9 allows either neighbour), plus 1 for a one-unit error of each of the three
// readbacks involved (ambient, direct, final). Shadowed pixels are never written after the
// ambient pass, so they read back exactly as the ambient image did.
inline constexpr double kAdditiveBound = 1 + 3;

// `ambient` is the image after the ambient pass, `direct` the direct light alone (both read back
// from the GL); `shadow` nonzero where the reference stencil marks shadow, `excluded` nonzero where
// it is unknown.
BlendDiff compareAdditive(const core::Image8& actual, const core::Image8& ambient, const core::Image8& direct,
                          const core::Image8& shadow, const core::Image8& excluded);

// min(255, ambient + direct) where lit, ambient in shadow, grey where excluded: for the report.
core::Image8 additiveComposite(const core::Image8& ambient, const core::Image8& direct, const core::Image8& shadow,
                         const core::Image8& excluded);

}  // namespace glassay::analysis::stencil
