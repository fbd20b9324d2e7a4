#include "cases/all_cases.hpp"
#include "cases/dot3/groups.hpp"

namespace glassay::cases {

void addDot3Limits(Registry& r);  // cases/dot3/limits.cpp

namespace dot3 {

void addAll(Registry& r) {
    addDot3Limits(r);
    addDot3TokenSets(r);
    addDot3Pipeline(r);
    addDot3Lattice(r);
    addDot3State(r);
    addDot3Normalization(r);
    addDot3Perspective(r);
    addDot3Primitives(r);
}

}  // namespace dot3

}  // namespace glassay::cases
