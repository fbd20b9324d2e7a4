#include "cases/all_cases.hpp"

namespace glassay::cases {

void addAll(Registry& r) {
    addCubemap(r);
    addAniso(r);
    addDot3(r);
    addStencil(r);
}

}  // namespace glassay::cases
