#include "reference/cubemap/texgen_sphere.hpp"

#include <cmath>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace glassay::reference::cubemap {

SphereMesh tessellatedSphere(int stacks, int slices) {
    SphereMesh m;
    const double pi = std::acos(-1.0);
    for (int i = 0; i <= stacks; ++i) {
        const double theta = pi * i / stacks;  // from +y down to -y
        for (int j = 0; j <= slices; ++j) {
            const double phi = 2 * pi * j / slices;
            const glm::dvec3 p(std::sin(theta) * std::cos(phi), std::cos(theta),
                               std::sin(theta) * std::sin(phi));
            m.positions.push_back(p);
            m.normals.push_back(p);
        }
    }
    const int row = slices + 1;
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            const int a = i * row + j, b = a + 1, c = a + row, d = c + 1;
            if (i > 0) m.triangles.push_back({a, c, b});  // no degenerate triangles at the poles
            if (i < stacks - 1) m.triangles.push_back({b, c, d});
        }
    return m;
}

glm::dvec3 texgenCoord(CubeTexgen mode, const glm::dmat4& modelview, const glm::dvec3& position,
                       const glm::dvec3& normal, bool normalize) {
    const glm::dvec4 eye = modelview * glm::dvec4(position, 1);
    const glm::dvec3 u = glm::normalize(glm::dvec3(eye) / eye.w);
    glm::dvec3 nf = glm::transpose(glm::inverse(glm::dmat3(modelview))) * normal;
    if (normalize) nf = glm::normalize(nf);
    if (mode == CubeTexgen::NormalMap) return nf;
    const glm::dvec3 r = u - 2.0 * nf * glm::dot(nf, u);
    if (mode == CubeTexgen::ReflectionMap) return r;
    const double m = 2 * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1) * (r.z + 1));
    const double s = r.x / m + 0.5, t = r.y / m + 0.5;
    return {2 * s - 1, 1 - 2 * t, 1};
}

TexgenSphere texgenSphereTriangles(const SphereMesh& mesh, const SphereView& view, CubeTexgen mode,
                                   int width, int height) {
    std::vector<CubeVertex> verts;
    verts.reserve(mesh.positions.size());
    for (size_t k = 0; k < mesh.positions.size(); ++k) {
        const glm::dvec4 eye = view.modelview * glm::dvec4(mesh.positions[k], 1);
        // glOrtho(-half, half, -half, half, ...): x_ndc = x_e / half; viewport 3.5.1 / 2.11.1.
        const glm::dvec2 window((eye.x / view.half + 1) * width / 2,
                                (eye.y / view.half + 1) * height / 2);
        verts.push_back({window, texgenCoord(mode, view.modelview, mesh.positions[k],
                                             mesh.normals[k] * view.normalScale, view.normalize)});
    }
    TexgenSphere out;
    const glm::dvec3 center(view.modelview * glm::dvec4(0, 0, 0, 1));
    for (auto t : mesh.triangles) {
        // The plane's outward normal in eye space: the mesh is convex, so a face is visible
        // exactly when that normal points toward an orthographic viewer looking down -z.
        glm::dvec3 e[3];
        for (int k = 0; k < 3; ++k)
            e[k] = glm::dvec3(view.modelview * glm::dvec4(mesh.positions[t[k]], 1));
        glm::dvec3 n = glm::cross(e[1] - e[0], e[2] - e[0]);
        if (glm::dot(n, (e[0] + e[1] + e[2]) / 3.0 - center) < 0) n = -n;
        if (n.z <= 0) continue;
        const glm::dvec2 a = verts[t[0]].window, b = verts[t[1]].window, c = verts[t[2]].window;
        const double area2 = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        if (area2 == 0) continue;
        if (area2 < 0) std::swap(t[1], t[2]);
        out.triangles.push_back({{verts[t[0]], verts[t[1]], verts[t[2]]}, 0, 0});
        out.drawn.push_back(t);
    }
    return out;
}

SphereMapAreas sphereMapAreas() {
    const double pi = std::acos(-1.0);
    // For a unit r with rz = cos(a): |(rx, ry)| / m = sin(a) / (2 sqrt(2 + 2 cos a))
    // = sin(a/2) / 2, so the hemisphere rz >= 0 (a <= 90 degrees) fills radius sin(45)/2.
    const double frontRadius = std::sin(pi / 4) / 2, fullRadius = 0.5;
    const double front = pi * frontRadius * frontRadius;
    const double disk = pi * fullRadius * fullRadius;
    return {front, disk - front, 1 - disk};
}

}  // namespace glassay::reference::cubemap
