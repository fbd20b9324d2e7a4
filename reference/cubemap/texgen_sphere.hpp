#pragma once
// The "bubble": a tessellated sphere whose cube coordinates come from REFLECTION_MAP or
// NORMAL_MAP texgen (glspec21 2.11.4), computed per vertex exactly as the spec says and then
// handed to the same per-pixel interpolation as given coordinates (pixel_expectations.hpp).
#include <array>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "reference/cubemap/pixel_expectations.hpp"

namespace glassay::reference::cubemap {

// SphereMap gives (s t) = (rx/m + 1/2, ry/m + 1/2), m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2), for a 2D
// texture. It is carried as the direction (2s - 1, 1 - 2t, 1), whose +Z face coordinates (table
// 3.19: sc = rx, tc = -ry, ma = rz) are exactly (s t); the map is affine in (s t), so
// interpolating it is interpolating (s t), and the cube bounds become the 2D texel bounds.
enum class CubeTexgen { ReflectionMap, NormalMap, SphereMap };

struct SphereMesh {
    std::vector<glm::dvec3> positions, normals;  // object space, unit sphere about the origin
    std::vector<std::array<int, 3>> triangles;
};
SphereMesh tessellatedSphere(int stacks, int slices);

// The texgen coordinate of one vertex: u = eye position / |eye position|, nf = the normal times
// the inverse transpose of the modelview's upper 3x3 (2.11.3), unit length only with NORMALIZE;
// REFLECTION_MAP gives r = u - 2 nf (nf . u), NORMAL_MAP gives nf.
glm::dvec3 texgenCoord(CubeTexgen mode, const glm::dmat4& modelview, const glm::dvec3& position,
                       const glm::dvec3& normal, bool normalize);

// The mesh drawn with `modelview` under glOrtho(-half, half, -half, half, near, far) into a
// width x height viewport, each vertex carrying its texgen coordinate; `normalScale` is the
// length of the normals passed to glNormal.
struct SphereView {
    glm::dmat4 modelview{1};
    double half = 1;
    double normalScale = 1;
    bool normalize = false;
};
// Only the triangles facing the viewer, wound counter-clockwise in window space: on a convex
// sphere they never overlap, so neither culling nor depth testing decides a pixel. `drawn` holds
// their mesh indices in that order, for the case to draw.
struct TexgenSphere {
    std::vector<CubeTriangle> triangles;
    std::vector<std::array<int, 3>> drawn;
};
TexgenSphere texgenSphereTriangles(const SphereMesh& mesh, const SphereView& view, CubeTexgen mode,
                                   int width, int height);

// How a sphere map's square divides among the environment (the rule of thumb is "40% front, 40%
// back, 20% wasted"): a reflection r lands at distance |(rx, ry)| / m from the centre, which is
// 1 / (2 sqrt 2) where rz = 0 and 1/2 as rz -> -1. Fractions of the unit square.
struct SphereMapAreas {
    double front, back, unused;
};
SphereMapAreas sphereMapAreas();

}  // namespace glassay::reference::cubemap
