#include "cases/all_cases.hpp"
#include "cases/dot3/groups.hpp"

namespace glassay::cases {

void addDot3(Registry& r) {
    addDot3Limits(r);
    addDot3TokenSets(r);
    addDot3Pipeline(r);
    addDot3Lattice(r);
    addDot3State(r);
    addDot3Normalization(r);
    addDot3Perspective(r);
    addDot3Primitives(r);
}

}  // namespace glassay::cases
