#include "cases/all_cases.hpp"
#include "cases/aniso/groups.hpp"

namespace glassay::cases::aniso {

void addAll(Registry& r) {
    addLimits(r);
    addState(r);
    addBaseline(r);
    addLevels(r);
    addQuality(r);
}

}  // namespace glassay::cases::aniso
