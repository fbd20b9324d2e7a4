#include "reference/stencil/homogeneous_triangle.hpp"

#include <algorithm>
#include <cmath>

namespace glassay::reference::stencil {

double Plane::gradient() const {
    return std::sqrt(a * a + b * b);
}

HomogeneousTriangle::HomogeneousTriangle(const glm::vec4* clip, int width, int height)
    : x0(0), y0(0), x1(width - 1), y1(height - 1) {
    // Columns: homogeneous window coordinates of each vertex (x_w * w, y_w * w, w).
    glm::dmat3 m;
    double z[3];
    bool allInFront = true;
    double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300;
    for (int i = 0; i < 3; ++i) {
        const glm::dvec4 v(clip[i]);
        m[i] = glm::dvec3((v.x + v.w) * 0.5 * width, (v.y + v.w) * 0.5 * height, v.w);
        z[i] = v.z;
        if (v.w > 0) {
            const double xw = m[i].x / v.w, yw = m[i].y / v.w;
            minX = std::min(minX, xw);
            maxX = std::max(maxX, xw);
            minY = std::min(minY, yw);
            maxY = std::max(maxY, yw);
            depthMagnitude = std::max(depthMagnitude, std::abs(0.5 * v.z / v.w + 0.5));
        } else {
            allInFront = false;
        }
    }
    det_ = glm::determinant(m);
    // Zero area to double precision: the GL generates no fragments for it (and any it did would
    // lie within the edge margin).
    degenerate_ =
        !(std::abs(det_) > 1e-12 * glm::length(m[0]) * glm::length(m[1]) * glm::length(m[2]));
    if (degenerate_) return;
    // Rows of M^-1: u_i = row_i . (X, Y, 1).
    const glm::dmat3 inv = glm::inverse(m);
    for (int i = 0; i < 3; ++i) {
        Plane p{inv[0][i], inv[1][i], inv[2][i]};
        const double g = p.gradient();
        edges_[i] = g > 0 ? Plane{p.a / g, p.b / g, p.c / g} : p;
        depth_.a += 0.5 * z[i] * inv[0][i];
        depth_.b += 0.5 * z[i] * inv[1][i];
        depth_.c += 0.5 * z[i] * inv[2][i];
    }
    depth_.c += 0.5;
    if (allInFront) {
        // Two pixels of slack beyond the projected vertices cover every margin used.
        x0 = std::max(0, static_cast<int>(std::floor(minX)) - 2);
        y0 = std::max(0, static_cast<int>(std::floor(minY)) - 2);
        x1 = std::min(width - 1, static_cast<int>(std::ceil(maxX)) + 2);
        y1 = std::min(height - 1, static_cast<int>(std::ceil(maxY)) + 2);
    }
}

}  // namespace glassay::reference::stencil
