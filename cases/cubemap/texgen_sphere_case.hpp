#pragma once
// The case body the texgen and spheremap groups share: a tessellated unit sphere drawn with
// REFLECTION_MAP, NORMAL_MAP or SPHERE_MAP texgen (glspec21 2.11.4), every pixel checked against
// the texel the interpolated per-vertex coordinates of the spec's formulas select.
#include <glm/vec3.hpp>

#include "harness/case.hpp"
#include "reference/cubemap/texgen_sphere.hpp"

namespace glassay::cases::cubemap {

// Where the sphere stands and what the GL gets as its normals.
struct SphereSetup {
    glm::dvec3 translate;
    double degrees;
    glm::dvec3 axis;
    double scale = 1;        // uniform modelview scale: normals leave it 1/scale long
    double normalScale = 1;  // length of the normals given to glNormal3f
    bool normalize = false;  // GL_NORMALIZE
};

// Draws the sphere under `mode` into a coded 32x32 cube map (a coded 2D texture for SPHERE_MAP)
// and judges every pixel.
Verdict texgenSphere(CaseContext& ctx, reference::cubemap::CubeTexgen mode,
                     const SphereSetup& setup);

}  // namespace glassay::cases::cubemap
