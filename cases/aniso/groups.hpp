#pragma once
// The aniso groups after limits, in cases/aniso/<group>.cpp; register.cpp adds them in order.
#include "harness/registry.hpp"

namespace glassay::cases {

void addAnisoState(Registry& r);
void addAnisoBaselines(Registry& r);
void addAnisoLevels(Registry& r);
void addAnisoQuality(Registry& r);
void addAnisoFilterComparison(Registry& r);

}  // namespace glassay::cases
