// The occluder meshes are closed and turned outward: silhouette extraction and the volumes'
// facing depend on it.
#include <gtest/gtest.h>

#include <map>
#include <utility>

#include "reference/stencil/meshes.hpp"

namespace glassay::reference::stencil {
namespace {

// Every directed edge appears once and its reverse once: closed and consistently oriented.
void expectClosed(const Mesh& m) {
    std::map<std::pair<int, int>, int> edges;
    for (const auto& t : m.triangles) {
        const int v[3] = {t.x, t.y, t.z};
        for (int e = 0; e < 3; ++e) ++edges[{v[e], v[(e + 1) % 3]}];
    }
    for (const auto& [edge, count] : edges) {
        EXPECT_EQ(count, 1) << edge.first << "->" << edge.second;
        EXPECT_EQ(edges.count({edge.second, edge.first}), 1u) << edge.first << "->" << edge.second;
    }
}

// Positive signed volume (divergence theorem) means outward normals; it also approximates the
// solid's volume.
double signedVolume(const Mesh& m) {
    double v = 0;
    for (const auto& t : m.triangles)
        v += glm::dot(m.vertices[t.x], glm::cross(m.vertices[t.y], m.vertices[t.z])) / 6;
    return v;
}

TEST(Meshes, SphereIsClosedAndOutward) {
    const Mesh m = sphereMesh({0.5, 1, -2}, 0.9, 18, 10);
    expectClosed(m);
    const double exact = 4.0 / 3.0 * 3.14159265358979 * 0.9 * 0.9 * 0.9;
    EXPECT_GT(signedVolume(m), 0.9 * exact);
    EXPECT_LT(signedVolume(m), exact);
}

TEST(Meshes, BoxIsClosedAndOutward) {
    const Mesh m = boxMesh({1, 2, 3}, {0.5, 1, 1.5});
    expectClosed(m);
    EXPECT_NEAR(signedVolume(m), 1 * 2 * 3, 1e-9);
}

TEST(Meshes, GroundFacesUp) {
    const Mesh m = groundMesh(10, 4);
    EXPECT_EQ(m.triangles.size(), 32u);
    for (const auto& t : m.triangles) {
        const glm::dvec3 n =
            glm::cross(m.vertices[t.y] - m.vertices[t.x], m.vertices[t.z] - m.vertices[t.x]);
        EXPECT_GT(n.y, 0);
    }
}

}  // namespace
}  // namespace glassay::reference::stencil
