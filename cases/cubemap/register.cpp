#include "cases/all_cases.hpp"
#include "cases/cubemap/groups.hpp"

namespace glassay::cases::cubemap {

void addAll(Registry& r) {
    addLimits(r);
    addExplicit(r);
    addTexgen(r);
    addSpheremap(r);
    addCompleteness(r);
    addEdgeFilter(r);
    addCompare(r);
}

}  // namespace glassay::cases::cubemap
