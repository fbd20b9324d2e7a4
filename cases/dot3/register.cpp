#include "cases/all_cases.hpp"
#include "cases/dot3/groups.hpp"

namespace glassay::cases::dot3 {

void addAll(Registry& r) {
    addLimits(r);
    addArb(r);
    addExt(r);
    addPipeline(r);
    addInterpolation(r);
    addLattice(r);
    addState(r);
    addErrors(r);
}

}  // namespace glassay::cases::dot3
