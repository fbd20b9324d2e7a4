#pragma once
// Closed triangle meshes of the shadow scene (ground, sphere, box), counter-clockwise seen from
// outside, with shared vertices so that silhouette edges can be found by vertex pairs.
#include <vector>

#include <glm/glm.hpp>

namespace glassay::reference::stencil {

struct Mesh {
    std::vector<glm::dvec3> vertices;
    std::vector<glm::ivec3> triangles;  // counter-clockwise seen from outside
};

// A UV sphere: `slices` around the y axis, `stacks` from pole to pole.
Mesh sphereMesh(glm::dvec3 center, double radius, int slices, int stacks);
// An axis-aligned box.
Mesh boxMesh(glm::dvec3 center, glm::dvec3 halfExtent);
// The plane y = 0 over [-half, half]^2 in n x n quads, facing +y. Tessellated so that no
// triangle is much larger than the view: large triangles cost depth precision in the GL.
Mesh groundMesh(double half, int n);

}  // namespace glassay::reference::stencil
