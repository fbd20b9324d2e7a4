#pragma once
// The cubemap groups, each in cases/cubemap/<group>.cpp; register.cpp adds them in report order.
#include "harness/registry.hpp"

namespace glassay::cases::cubemap {

void addLimits(Registry& r);
void addExplicit(Registry& r);
void addTexgen(Registry& r);
void addSpheremap(Registry& r);
void addCompleteness(Registry& r);
void addEdgeFilter(Registry& r);
void addCompare(Registry& r);

}  // namespace glassay::cases::cubemap
