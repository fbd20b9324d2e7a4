#pragma once
// The stencil groups, each registered from the file of its name (cases/stencil/<group>.cpp);
// register.cpp calls them in report order.
#include "harness/registry.hpp"

namespace glassay::cases::stencil {

// stencil.limits.*: the stencil state and buffers shadow volumes depend on (limits.cpp), and,
// reported after the other groups, the errors and state queries of the stencil commands.
void addLimitsGroup(Registry& r);
void addLimitQueriesGroup(Registry& r);
// stencil.volume.*: every shadow-volume technique's stencil counts, exactly, per pixel.
void addVolumeGroup(Registry& r);
// stencil.layers.*: enough copies of the volumes that the counts pass 255.
void addLayersGroup(Registry& r);
// stencil.shade.*: the shadowed image, for each way of shading with the INVERT mask.
void addShadeGroup(Registry& r);
// stencil.semantics.*: each op, mask, compare function and face, over a lattice of start values.
void addSemanticsGroup(Registry& r);

}  // namespace glassay::cases::stencil
