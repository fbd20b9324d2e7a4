#include "cases/all_cases.hpp"

namespace glassay::cases {

void addAniso(Registry& r) {
    addAnisoLimits(r);
}

}  // namespace glassay::cases
