#pragma once
#include "harness/registry.hpp"

namespace glassay::cases {

// stencil.volume.*: every shadow-volume technique's stencil counts, exactly, per pixel.
void addStencilVolumes(Registry& r);
// stencil.shade.*: the shadowed image, for the seed talk's ways of shading with the mask.
void addStencilShading(Registry& r);
// stencil.semantics.*: each op, mask, compare function and face, over a lattice of start values.
void addStencilSemantics(Registry& r);
// stencil.limits.* for errors and state queries beyond those in limits.cpp.
void addStencilQueries(Registry& r);

}  // namespace glassay::cases
