#include "cases/all_cases.hpp"

namespace glassay::cases {

void addStencil(Registry& r) {
    addStencilLimits(r);
}

}  // namespace glassay::cases
