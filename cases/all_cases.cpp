#include "cases/all_cases.hpp"

namespace glassay::cases {

void addAll(Registry& r) {
    addCubemapLimits(r);
    addAnisoLimits(r);
    addDot3Limits(r);
    addStencilLimits(r);
}

}  // namespace glassay::cases
