#include "cases/all_cases.hpp"
#include "cases/stencil/volume_cases.hpp"

namespace glassay::cases {

void addStencilLimits(Registry& r);  // cases/stencil/limits.cpp

namespace stencil {

void addAll(Registry& r) {
    addStencilLimits(r);
    addStencilVolumes(r);
    addStencilShading(r);
    addStencilSemantics(r);
    addStencilQueries(r);
}

}  // namespace stencil

}  // namespace glassay::cases
