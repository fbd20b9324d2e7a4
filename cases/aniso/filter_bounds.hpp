#pragma once
// Per-pixel bounds for the bands under one of the spec's isotropic filters: every value
// glspec21 3.8.8 / 3.8.9 allow, turned into 8-bit framebuffer values.
#include <vector>

#include "analysis/aniso/range_check.hpp"
#include "cases/aniso/textured_bands.hpp"

namespace glassay::cases::aniso {

struct FilterExpectation {
    analysis::aniso::Bounds bounds;
    core::Image8 ideal;  // the filter at eq. 3.21's rho with no error: the picture
};

// Which spec's freedom in rho: glspec21 3.8.8 (the fixed-function cases) or glspec46.core /
// es_spec_3.2 8.14.1 (the shader cases). See reference/aniso/lod.hpp.
enum class RhoBounds { Glspec21, Gl46 };

// lambdaSlack: see reference/aniso/lod.hpp.
FilterExpectation filterExpectation(const ref::MipChain& tex, const ref::Sampling& sampling,
                                    const std::vector<Band>& bands, int width, int height,
                                    double lambdaSlack, RhoBounds rho = RhoBounds::Glspec21);

// The lambda interval filterExpectation allows on the plane `m`.
ref::LambdaRange allowedLambda(const ref::AffineMap& m, double lambdaSlack, RhoBounds rho);

// The 8-bit values a real result in [lo, hi] may be stored as: rounded to nearest (glspec21
// 2.14.9), one unit more either way for the harmless one-unit readback change, and one unit per
// filtering stage that may keep its intermediate at the texels' 8-bit precision.
int lowerBound(float lo, int stages);
int upperBound(float hi, int stages);

}  // namespace glassay::cases::aniso
