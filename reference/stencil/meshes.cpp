#include "reference/stencil/meshes.hpp"

#include <cmath>
#include <numbers>

namespace glassay::reference::stencil {

Mesh sphereMesh(glm::dvec3 center, double radius, int slices, int stacks) {
    Mesh m;
    const double pi = std::numbers::pi;
    m.vertices.push_back(center + glm::dvec3(0, radius, 0));  // north pole: index 0
    for (int s = 1; s < stacks; ++s) {
        const double theta = pi * s / stacks;
        for (int k = 0; k < slices; ++k) {
            const double phi = 2 * pi * k / slices;
            m.vertices.push_back(center + radius * glm::dvec3(std::sin(theta) * std::cos(phi),
                                                              std::cos(theta),
                                                              -std::sin(theta) * std::sin(phi)));
        }
    }
    const int south = static_cast<int>(m.vertices.size());
    m.vertices.push_back(center - glm::dvec3(0, radius, 0));
    auto ring = [&](int s, int k) { return 1 + (s - 1) * slices + (k % slices); };
    for (int k = 0; k < slices; ++k) m.triangles.push_back({0, ring(1, k), ring(1, k + 1)});
    for (int s = 1; s + 1 < stacks; ++s) {
        for (int k = 0; k < slices; ++k) {
            m.triangles.push_back({ring(s, k), ring(s + 1, k), ring(s + 1, k + 1)});
            m.triangles.push_back({ring(s, k), ring(s + 1, k + 1), ring(s, k + 1)});
        }
    }
    for (int k = 0; k < slices; ++k)
        m.triangles.push_back({south, ring(stacks - 1, k + 1), ring(stacks - 1, k)});
    return m;
}

Mesh boxMesh(glm::dvec3 c, glm::dvec3 h) {
    Mesh m;
    for (int i = 0; i < 8; ++i)
        m.vertices.push_back(c + h * glm::dvec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
    // Each face as a quad a, b, c, d counter-clockwise seen from outside.
    const int faces[6][4] = {{1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3},
                             {0, 1, 5, 4}, {4, 5, 7, 6}, {0, 2, 3, 1}};
    for (const auto& f : faces) {
        m.triangles.push_back({f[0], f[1], f[2]});
        m.triangles.push_back({f[0], f[2], f[3]});
    }
    return m;
}

Mesh groundMesh(double half, int n) {
    Mesh m;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            m.vertices.push_back({-half + 2 * half * i / n, 0.0, -half + 2 * half * j / n});
    auto at = [&](int i, int j) { return j * (n + 1) + i; };
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            // +z is toward the viewer of a +y normal when x goes right: (i,j+1) before (i+1,j+1).
            m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
            m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
        }
    }
    return m;
}

}  // namespace glassay::reference::stencil
