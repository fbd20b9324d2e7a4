#pragma once
#include "harness/registry.hpp"

namespace glassay::cases {

// stencil.volume.*: every shadow-volume technique's stencil counts, exactly, per pixel.
void addStencilVolumes(Registry& r);
// stencil.shade.*: the shadowed image, for the seed talk's ways of shading with the mask.
void addStencilShading(Registry& r);

}  // namespace glassay::cases
