#include "reference/cubemap/env_compare.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "reference/cubemap/face_selection.hpp"

namespace glassay::reference::cubemap {

namespace {

const double kPi = std::acos(-1.0);

int nearestIndex(double s, int n) {
    return std::clamp(int(std::floor(s * n)), 0, n - 1);
}

}  // namespace

std::optional<glm::dvec3> sphereMapTexelDirection(int i, int j, int n) {
    const double x = 2 * (i + 0.5) / n - 1, y = 2 * (j + 0.5) / n - 1;
    const double rho2 = x * x + y * y;
    if (rho2 > 1) return std::nullopt;
    const double nz = std::sqrt(1 - rho2);
    return glm::dvec3(2 * nz * x, 2 * nz * y, 2 * nz * nz - 1);
}

void sphereMapTexel(const glm::dvec3& r, int n, int& i, int& j) {
    const double m = 2 * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1) * (r.z + 1));
    const double s = m > 0 ? r.x / m + 0.5 : 0.5, t = m > 0 ? r.y / m + 0.5 : 0.5;
    i = nearestIndex(s, n), j = nearestIndex(t, n);
}

glm::dvec3 cubeTexelDirection(int face, int i, int j, int n) {
    const FaceRow& row = faceRow(face);
    const double sc = 2 * (i + 0.5) / n - 1, tc = 2 * (j + 0.5) / n - 1;
    glm::dvec3 r(0);
    r[row.axis] = row.sign;
    r[row.scAxis] = row.scSign * sc;
    r[row.tcAxis] = row.tcSign * tc;
    return glm::normalize(r);
}

double angleDegrees(const glm::dvec3& a, const glm::dvec3& b) {
    return unitAngleDegrees(glm::normalize(a), glm::normalize(b));
}

double unitAngleDegrees(const glm::dvec3& ua, const glm::dvec3& ub) {
    const double c = glm::dot(ua, ub);
    return std::acos(std::clamp(c, -1.0, 1.0)) * 180 / kPi;
}

double lookupErrorDegrees(EnvTechnique t, const glm::dvec3& r, int n) {
    if (t == EnvTechnique::SphereMap) {
        int i, j;
        sphereMapTexel(glm::normalize(r), n, i, j);
        return angleDegrees(r, sphereMapTexelDirection(i, j, n).value_or(glm::dvec3(0, 0, -1)));
    }
    const int face = selectFace(r);
    const FaceST st = faceST(face, r);
    return angleDegrees(r,
                        cubeTexelDirection(face, nearestIndex(st.s, n), nearestIndex(st.t, n), n));
}

std::vector<ErrorAtAngle> lookupErrorByAngle(EnvTechnique t, int n, double angleStep,
                                             double azimuthStep) {
    std::vector<ErrorAtAngle> out;
    for (double a = 0; a <= 180 + 1e-9; a += angleStep) {
        ErrorAtAngle e{a, 0, 0};
        int count = 0;
        // Off the exact axis by a hair: at 0 and 180 degrees every azimuth is the same point.
        const double th = std::clamp(a, 1e-3, 180 - 1e-3) * kPi / 180;
        for (double phi = 0; phi < 360; phi += azimuthStep, ++count) {
            const double p = phi * kPi / 180;
            const glm::dvec3 d(std::sin(th) * std::cos(p), std::sin(th) * std::sin(p),
                               std::cos(th));
            const double err = lookupErrorDegrees(t, d, n);
            e.max = std::max(e.max, err);
            e.mean += err;
        }
        e.mean /= std::max(count, 1);
        out.push_back(e);
    }
    return out;
}

SphereMapTexelSplit sphereMapTexelSplit(int n) {
    SphereMapTexelSplit s{0, 0, 0};
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const auto d = sphereMapTexelDirection(i, j, n);
            (d ? (d->z >= 0 ? s.front : s.back) : s.unused) += 1;
        }
    const double total = double(n) * n;
    return {s.front / total, s.back / total, s.unused / total};
}

glm::dvec3 environment(const glm::dvec3& d) {
    const glm::dvec3 u = glm::normalize(d);
    const double theta = std::acos(std::clamp(u.z, -1.0, 1.0)) * 180 / kPi;  // from the front
    double phi = std::atan2(u.y, u.x) * 180 / kPi;
    if (phi < 0) phi += 360;
    const bool light = (int(theta / 30) + int(phi / 30)) % 2 == 0;
    const bool front = u.z >= 0;
    if (front) return light ? glm::dvec3(240, 200, 80) : glm::dvec3(150, 60, 20);
    return light ? glm::dvec3(90, 200, 240) : glm::dvec3(20, 50, 140);
}

std::optional<glm::dvec3> exactReflection(double xe, double ye, const glm::dvec3& center,
                                          double radius) {
    const double dx = xe - center.x, dy = ye - center.y;
    const double h2 = radius * radius - dx * dx - dy * dy;
    if (h2 < 0) return std::nullopt;
    const glm::dvec3 p(xe, ye, center.z + std::sqrt(h2));  // the near side, facing the viewer
    const glm::dvec3 n = (p - center) / radius;
    const glm::dvec3 u = glm::normalize(p);
    return u - 2.0 * n * glm::dot(n, u);
}

}  // namespace glassay::reference::cubemap
