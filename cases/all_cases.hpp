#pragma once
#include "harness/registry.hpp"

namespace glassay::cases {

// Every case of every feature, in report order.
void addAll(Registry& r);

void addCubemapLimits(Registry& r);
void addAnisoLimits(Registry& r);
void addDot3Limits(Registry& r);
void addStencilLimits(Registry& r);

}  // namespace glassay::cases
