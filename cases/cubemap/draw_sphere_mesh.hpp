#pragma once
// Drawing the tessellated sphere of the texgen cases (reference/cubemap/texgen_sphere.hpp).
#include <array>
#include <span>

#include "harness/case.hpp"
#include "reference/cubemap/texgen_sphere.hpp"

namespace glassay::cases::cubemap {

// Sets TEXTURE_GEN_MODE `mode` for S, T and R (S and T for SPHERE_MAP, an error for R) and
// enables their generation. Done after the modelview is loaded: texgen state does not depend on
// it, but a driver might.
void enableTexgen(const gl::Api& gl, reference::cubemap::CubeTexgen mode);

// Loads the projection glOrtho(-half, half, -half, half, 0.25, 20) (the texgen cases place
// their spheres between those planes) and the view's modelview, leaving MODELVIEW current.
void loadSphereView(const gl::Api& gl, const reference::cubemap::SphereView& view);

// The `drawn` triangles of `mesh` in one Begin/End with glNormal3f (the mesh normal times
// `normalScale`) and glVertex3f at object positions: texgen makes the (s t r) from them.
void drawSphereMesh(const gl::Api& gl, const reference::cubemap::SphereMesh& mesh,
                    std::span<const std::array<int, 3>> drawn, double normalScale = 1);

}  // namespace glassay::cases::cubemap
