#include "cases/all_cases.hpp"
#include "cases/aniso/groups.hpp"

namespace glassay::cases {

void addAniso(Registry& r) {
    addAnisoLimits(r);
    addAnisoState(r);
    addAnisoBaselines(r);
    addAnisoLevels(r);
    addAnisoQuality(r);
    addAnisoFilterComparison(r);
}

}  // namespace glassay::cases
