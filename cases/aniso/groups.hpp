#pragma once
// The aniso groups, each in cases/aniso/<group>.cpp; register.cpp adds them in report order.
#include "harness/registry.hpp"

namespace glassay::cases::aniso {

void addLimits(Registry& r);
void addState(Registry& r);
void addBaseline(Registry& r);
void addLevels(Registry& r);
void addQuality(Registry& r);

}  // namespace glassay::cases::aniso
