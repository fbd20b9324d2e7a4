// REFLECTION_MAP and NORMAL_MAP texgen on a tessellated mirror sphere (glspec21 2.11.4,
// ARB_texture_cube_map, NV_texgen_reflection): the GL generates (s t r) per vertex, interpolates
// them, and every pixel must then sample the face and texel of table 3.19 for the interpolation
// of the per-vertex coordinates the spec's formulas give.
#include "cases/cubemap/requirements.hpp"
#include "cases/cubemap/texgen_sphere_case.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::cubemap {

namespace {

namespace rc = reference::cubemap;

struct TexgenCase {
    const char* name;
    const char* what;
    rc::CubeTexgen mode;
    SphereSetup setup;

    std::string id() const { return std::string("cubemap.texgen.") + name; }
    std::string description() const { return what; }
    Requirements requirements() const { return cubeMaps(); }
    // ES 1.1 has both modes through glTexGeniOES on TEXTURE_GEN_STR_OES (OES_texture_cube_map
    // 2.11.4), normals from a normal array.
    std::vector<ClientApi> apis() const { return apisOf(true); }
    Requirements requirements(ClientApi a) const {
        return a == ClientApi::Gl ? requirements() : esCubeMaps();
    }
};

constexpr rc::CubeTexgen kReflection = rc::CubeTexgen::ReflectionMap;
constexpr rc::CubeTexgen kNormal = rc::CubeTexgen::NormalMap;

const TexgenCase kTexgen[] = {
    {"reflection_front",
     "REFLECTION_MAP on a rotated unit sphere seen from the front",
     kReflection,
     {{0, 0, -3}, 35, {1, 1, 0}}},
    {"reflection_near_offset",
     "REFLECTION_MAP on a sphere near the eye and off axis, so u varies widely",
     kReflection,
     {{0.3, -0.2, -1.6}, 120, {0.2, 1, 0.3}}},
    {"reflection_scaled_normalize",
     "REFLECTION_MAP under a scaling modelview with NORMALIZE: nf is unit length",
     kReflection,
     {{-0.2, 0.25, -2}, -60, {1, 0, 0.4}, 0.75, 1, true}},
    {"reflection_scaled_unnormalized",
     "REFLECTION_MAP under a scaling modelview without NORMALIZE: the formula uses nf as it "
     "is, 4/3 long",
     kReflection,
     {{-0.2, 0.25, -2}, -60, {1, 0, 0.4}, 0.75, 1, false}},
    {"reflection_long_normals_normalize",
     "REFLECTION_MAP with normals 1.6 long given to glNormal, NORMALIZE on",
     kReflection,
     {{0.1, 0.1, -2.5}, 200, {0.5, 0.2, 1}, 1, 1.6, true}},
    {"normal_map_rotated",
     "NORMAL_MAP on a rotated unit sphere",
     kNormal,
     {{0, 0, -3}, 50, {0.3, 1, 0.2}}},
    {"normal_map_scaled_normalize",
     "NORMAL_MAP under a scaling modelview with long normals and NORMALIZE",
     kNormal,
     {{0.2, -0.1, -2}, -75, {1, 0.5, 0}, 0.75, 1.6, true}},
};

}  // namespace

void addTexgen(Registry& r) {
    addRows(r, kTexgen, [](CaseContext& ctx, const TexgenCase& row) {
        return texgenSphere(ctx, row.mode, row.setup);
    });
}

}  // namespace glassay::cases::cubemap
