#include "cases/all_cases.hpp"
#include "cases/aniso/groups.hpp"

namespace glassay::cases {

void addAnisoLimits(Registry& r);  // cases/aniso/limits.cpp

namespace aniso {

void addAll(Registry& r) {
    addAnisoLimits(r);
    addAnisoState(r);
    addAnisoBaselines(r);
    addAnisoLevels(r);
    addAnisoQuality(r);
    addAnisoFilterComparison(r);
}

}  // namespace aniso

}  // namespace glassay::cases
