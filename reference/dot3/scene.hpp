#pragma once
// The scene DOT3 bump mapping is drawn on: a quad tilted in object space, seen face-on through an
// orthographic camera, lit by a positional light circling above it. Per vertex the light vector is
// rotated into the quad's tangent space (tangent_space.hpp) and encoded as the primary color.
#include <array>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace glassay::reference::dot3 {

struct BumpScene {
    glm::dvec3 tangent, bitangent, normal, center;
    double size = 2.0;
    glm::dquat toTangent;
};

BumpScene tiltedQuad();

// The light at `angle` radians on its circle above the quad.
glm::dvec3 circlingLight(const BumpScene& s, double angle);

// The encoded light color of every vertex of an n x n grid over the quad, row-major from the
// corner at -tangent -bitangent ((n+1)^2 entries, as gridMesh expects).
std::vector<std::array<int, 4>> vertexLightColors(const BumpScene& s, glm::dvec3 light, int n);

}  // namespace glassay::reference::dot3
