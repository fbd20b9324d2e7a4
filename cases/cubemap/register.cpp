#include "cases/all_cases.hpp"

namespace glassay::cases {

void addCubemap(Registry& r) {
    addCubemapLimits(r);
}

}  // namespace glassay::cases
