#pragma once
// The dot3 case groups beside dot3.limits (declared in cases/all_cases.hpp).
#include "harness/registry.hpp"

namespace glassay::cases {
void addDot3TokenSets(Registry& r);
void addDot3Pipeline(Registry& r);
void addDot3Lattice(Registry& r);
void addDot3State(Registry& r);
void addDot3Normalization(Registry& r);
void addDot3Perspective(Registry& r);
void addDot3Primitives(Registry& r);
}  // namespace glassay::cases
