#pragma once
#include "harness/registry.hpp"

namespace glassay::cases {

// Every case of every feature, in report order.
void addAll(Registry& r);

// One per feature, in cases/<feature>/register.cpp: that feature's groups in report order.
void addCubemap(Registry& r);
void addAniso(Registry& r);
void addDot3(Registry& r);
void addStencil(Registry& r);

// The *.limits.* groups, in cases/<feature>/limits.cpp.
void addCubemapLimits(Registry& r);
void addAnisoLimits(Registry& r);
void addDot3Limits(Registry& r);
void addStencilLimits(Registry& r);

}  // namespace glassay::cases
