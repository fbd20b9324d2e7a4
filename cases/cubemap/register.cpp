#include "cases/all_cases.hpp"

namespace glassay::cases {

void addCubemapExplicit(Registry& r);
void addCubemapTexgen(Registry& r);
void addCubemapCompleteness(Registry& r);
void addCubemapEdgeFilter(Registry& r);
void addCubemapCompare(Registry& r);

void addCubemapLimits(Registry& r);  // cases/cubemap/limits.cpp

namespace cubemap {

void addAll(Registry& r) {
    addCubemapLimits(r);
    addCubemapExplicit(r);
    addCubemapTexgen(r);
    addCubemapCompleteness(r);
    addCubemapEdgeFilter(r);
    addCubemapCompare(r);
}

}  // namespace cubemap

}  // namespace glassay::cases
