// SPHERE_MAP texgen on a tessellated mirror sphere into a 2D texture (glspec21 2.11.4): the GL
// generates (s t) per vertex, interpolates them, and every pixel must sample the texel of 3.8.8
// for the interpolation of the per-vertex coordinates the spec's formula gives.
#include "cases/cubemap/requirements.hpp"
#include "cases/cubemap/texgen_sphere_case.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::cubemap {

namespace {

struct SphereMapCase {
    const char* name;
    const char* what;
    SphereSetup setup;

    std::string id() const { return std::string("cubemap.spheremap.") + name; }
    std::string description() const { return what; }
    Requirements requirements() const { return sphereMaps(); }
};

const SphereMapCase kSphereMap[] = {
    {"front",
     "SPHERE_MAP on a rotated unit sphere, into a 2D texture",
     {{0, 0, -3}, 35, {1, 1, 0}}},
    {"near_offset",
     "SPHERE_MAP on a sphere near the eye and off axis, into a 2D texture",
     {{0.3, -0.2, -1.6}, 120, {0.2, 1, 0.3}}},
};

}  // namespace

void addSpheremap(Registry& r) {
    addRows(r, kSphereMap, [](CaseContext& ctx, const SphereMapCase& row) {
        return texgenSphere(ctx, reference::cubemap::CubeTexgen::SphereMap, row.setup);
    });
}

}  // namespace glassay::cases::cubemap
