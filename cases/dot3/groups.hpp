#pragma once
// The dot3 groups, one file each (cases/dot3/<group>.cpp registers dot3.<group>.*); register.cpp
// adds them in report order.
#include "harness/registry.hpp"

namespace glassay::cases::dot3 {

void addLimits(Registry& r);         // limits.cpp
void addArb(Registry& r);            // arb.cpp
void addExt(Registry& r);            // ext.cpp
void addPipeline(Registry& r);       // pipeline.cpp
void addInterpolation(Registry& r);  // interpolation.cpp
void addLattice(Registry& r);        // lattice.cpp
void addState(Registry& r);          // state.cpp
void addErrors(Registry& r);         // errors.cpp

}  // namespace glassay::cases::dot3
