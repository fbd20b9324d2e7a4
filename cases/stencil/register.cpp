#include "cases/all_cases.hpp"
#include "cases/stencil/groups.hpp"

namespace glassay::cases::stencil {

void addAll(Registry& r) {
    addLimitsGroup(r);
    addVolumeGroup(r);
    addLayersGroup(r);
    addShadeGroup(r);
    addSemanticsGroup(r);
    addLimitQueriesGroup(r);
}

}  // namespace glassay::cases::stencil
