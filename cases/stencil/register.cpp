#include "cases/all_cases.hpp"
#include "cases/stencil/volume_cases.hpp"

namespace glassay::cases {

void addStencil(Registry& r) {
    addStencilLimits(r);
    addStencilVolumes(r);
    addStencilShading(r);
    addStencilSemantics(r);
    addStencilQueries(r);
}

}  // namespace glassay::cases
