#include "reference/stencil/shadow_scene.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "reference/stencil/homogeneous_triangle.hpp"

namespace glassay::reference::stencil {

glm::dmat4 projectionMatrix(const View& v, double aspect) {
    const double f = 1.0 / std::tan(v.fovyDegrees * std::numbers::pi / 360.0);
    glm::dmat4 p(0.0);
    p[0][0] = f / aspect;
    p[1][1] = f;
    p[2][3] = -1;
    if (v.infiniteFar) {
        p[2][2] = kInfiniteFarEpsilon - 1;
        p[3][2] = (kInfiniteFarEpsilon - 2) * v.zNear;
    } else {
        p[2][2] = -(v.zFar + v.zNear) / (v.zFar - v.zNear);
        p[3][2] = -2 * v.zFar * v.zNear / (v.zFar - v.zNear);
    }
    return p;
}

glm::dmat4 viewMatrix(const View& v) {
    return glm::lookAt(v.eye, v.target, glm::dvec3(0, 1, 0));
}

namespace {

struct Builder {
    glm::dmat4 mvp;
    ClipTriangles& out;
    void add(const glm::dvec4& a, const glm::dvec4& b, const glm::dvec4& c, int twin,
             std::array<std::uint8_t, 4> color = {0, 0, 0, 255}) {
        for (const auto& p : {a, b, c}) {
            out.vertices.push_back(glm::vec4(mvp * p));
            out.colors.push_back(color);
        }
        out.twin.push_back(twin);
    }
};

glm::dvec3 faceNormal(const Mesh& m, const glm::ivec3& t) {
    return glm::cross(m.vertices[t.y] - m.vertices[t.x], m.vertices[t.z] - m.vertices[t.x]);
}

// Flat Lambert shading of the scene image, 8-bit so that the GL stores it exactly.
std::array<std::uint8_t, 4> shade(glm::dvec3 albedo, glm::dvec3 n, glm::dvec3 p, glm::dvec3 light) {
    const double d = std::max(0.0, glm::dot(glm::normalize(n), glm::normalize(light - p)));
    std::array<std::uint8_t, 4> c{};
    for (int i = 0; i < 3; ++i)
        c[i] = static_cast<std::uint8_t>(std::lround(255 * albedo[i] * (0.25 + 0.75 * d)));
    c[3] = 255;
    return c;
}

}  // namespace

ShadowScene buildShadowScene(const SceneSpec& spec, const VolumeOptions& options, int width,
                             int height) {
    ShadowScene s;
    const glm::dmat4 mvp =
        projectionMatrix(spec.view, static_cast<double>(width) / height) * viewMatrix(spec.view);
    Builder scene{mvp, s.scene}, volumes{mvp, s.volumes};
    const glm::dvec3 L = spec.light;

    auto addSurface = [&](const Mesh& m, glm::dvec3 albedo) {
        std::vector<int> ids;
        for (const auto& t : m.triangles) {
            const glm::dvec3 centroid = (m.vertices[t.x] + m.vertices[t.y] + m.vertices[t.z]) / 3.0;
            ids.push_back(static_cast<int>(s.scene.size()));
            scene.add(glm::dvec4(m.vertices[t.x], 1), glm::dvec4(m.vertices[t.y], 1),
                      glm::dvec4(m.vertices[t.z], 1), -1,
                      shade(albedo, faceNormal(m, t), centroid, L));
        }
        return ids;
    };
    addSurface(spec.ground, {0.55, 0.65, 0.45});
    std::vector<std::vector<int>> occluderIds;
    const glm::dvec3 albedos[] = {{0.85, 0.3, 0.25}, {0.3, 0.45, 0.85}, {0.8, 0.75, 0.3}};
    for (std::size_t i = 0; i < spec.occluders.size(); ++i)
        occluderIds.push_back(addSurface(spec.occluders[i], albedos[i % 3]));

    auto extrude = [&](const glm::dvec3& p) {
        if (options.extrusion == Extrusion::Infinite) return glm::dvec4(p - L, 0.0);
        return glm::dvec4(L + (p - L) * kExtrusionScale, 1.0);
    };
    for (std::size_t o = 0; o < spec.occluders.size(); ++o) {
        const Mesh& m = spec.occluders[o];
        std::vector<bool> lit;
        for (const auto& t : m.triangles)
            lit.push_back(glm::dot(faceNormal(m, t), L - m.vertices[t.x]) > 0);
        // Directed edges of lit triangles; a silhouette edge is one whose reverse belongs to an
        // unlit triangle.
        std::map<std::pair<int, int>, bool> edgeLit;
        for (std::size_t i = 0; i < m.triangles.size(); ++i) {
            const auto& t = m.triangles[i];
            const int v[3] = {t.x, t.y, t.z};
            for (int e = 0; e < 3; ++e) edgeLit[{v[e], v[(e + 1) % 3]}] = lit[i];
        }
        for (std::size_t i = 0; i < m.triangles.size(); ++i) {
            if (!lit[i]) continue;
            const auto& t = m.triangles[i];
            const int v[3] = {t.x, t.y, t.z};
            for (int e = 0; e < 3; ++e) {
                const int a = v[e], b = v[(e + 1) % 3];
                if (edgeLit.at({b, a})) continue;
                // The lit triangle holds a->b, so the side holds b->a: the closed volume is
                // consistently oriented, every face turned outward.
                const glm::dvec4 A(m.vertices[a], 1), B(m.vertices[b], 1);
                const glm::dvec4 A2 = extrude(m.vertices[a]), B2 = extrude(m.vertices[b]);
                volumes.add(B, A, A2, -1);
                volumes.add(B, A2, B2, -1);
            }
        }
        if (!options.caps) continue;
        for (std::size_t i = 0; i < m.triangles.size(); ++i) {
            const auto& t = m.triangles[i];
            if (lit[i])
                volumes.add(glm::dvec4(m.vertices[t.x], 1), glm::dvec4(m.vertices[t.y], 1),
                            glm::dvec4(m.vertices[t.z], 1), occluderIds[o][i]);
        }
        for (std::size_t i = 0; i < m.triangles.size(); ++i) {
            const auto& t = m.triangles[i];
            if (!lit[i])
                volumes.add(extrude(m.vertices[t.x]), extrude(m.vertices[t.y]),
                            extrude(m.vertices[t.z]), -1);
        }
    }
    return s;
}

bool facesEye(const ClipTriangles& t, std::size_t i, int width, int height) {
    return HomogeneousTriangle(&t.vertices[3 * i], width, height).determinant() > 0;
}

ClipTriangles byFacing(const ClipTriangles& t, int width, int height, bool eyeFacingFirst) {
    ClipTriangles out;
    for (int pass = 0; pass < 2; ++pass) {
        for (std::size_t i = 0; i < t.size(); ++i) {
            if (facesEye(t, i, width, height) != (eyeFacingFirst == (pass == 0))) continue;
            for (int k = 0; k < 3; ++k) {
                out.vertices.push_back(t.vertices[3 * i + k]);
                out.colors.push_back(t.colors[3 * i + k]);
            }
            out.twin.push_back(t.twin[i]);
        }
    }
    return out;
}

ClipTriangles reversedWinding(ClipTriangles t) {
    for (std::size_t i = 0; i < t.size(); ++i) {
        std::swap(t.vertices[3 * i + 1], t.vertices[3 * i + 2]);
        std::swap(t.colors[3 * i + 1], t.colors[3 * i + 2]);
        // Another vertex order is other vertex data: invariance no longer promises equal depth.
        t.twin[i] = -1;
    }
    return t;
}

}  // namespace glassay::reference::stencil
