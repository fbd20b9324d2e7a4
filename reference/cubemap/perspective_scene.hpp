#pragma once
// The perspective drawing: the six face tiles of the explicit scene laid on a plane that recedes
// from the eye under glFrustum, so that clip w differs from vertex to vertex and (s t r) must be
// interpolated perspective-correctly (glspec21 3.5.1, equation 3.8). Affine interpolation in
// window space bends each tile's coordinates toward the near edge and breaks them at the
// diagonal.
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "reference/cubemap/pixel_expectations.hpp"

namespace glassay::reference::cubemap {

struct PerspectiveScene {
    glm::dmat4 projection{1};              // glFrustum(-1, 1, -1, 1, kNear, kFar), as floats
    std::vector<glm::dvec3> eyePositions;  // three per triangle, what glVertex3f gets
    std::vector<CubeTriangle> triangles;   // window position, clip w and (s t r) per vertex
};
inline constexpr double kPerspectiveNear = 1, kPerspectiveFar = 20;

PerspectiveScene perspectiveScene(int width, int height);

}  // namespace glassay::reference::cubemap
