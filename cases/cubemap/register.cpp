#include "cases/all_cases.hpp"

namespace glassay::cases {

// Groups other than limits are declared here: cases/all_cases.hpp belongs to the harness.
void addCubemapExplicit(Registry& r);
void addCubemapTexgen(Registry& r);
void addCubemapCompleteness(Registry& r);
void addCubemapEdgeFilter(Registry& r);
void addCubemapCompare(Registry& r);

void addCubemap(Registry& r) {
    addCubemapLimits(r);
    addCubemapExplicit(r);
    addCubemapTexgen(r);
    addCubemapCompleteness(r);
    addCubemapEdgeFilter(r);
    addCubemapCompare(r);
}

}  // namespace glassay::cases
