#include "reference/dot3/raster.hpp"

#include <algorithm>
#include <cmath>

#include "reference/dot3/precision.hpp"

namespace glassay::reference::dot3 {

namespace {
double cross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// The barycentric coordinates of pixel centre p in triangle t, when p lies in it (edges
// included, within rounding).
std::optional<Barycentric> inTriangle(const Mesh& mesh, int t, glm::dvec2 p) {
    const auto& tri = mesh.triangles[t];
    const glm::dvec2 pa = mesh.positions[tri[0]], pb = mesh.positions[tri[1]],
                     pc = mesh.positions[tri[2]];
    // Outside the bounding box (with the edge tolerance's margin) it cannot hold p: most of a
    // mesh's triangles are rejected here, before any division.
    constexpr double kMargin = 1e-6;
    if (p.x < std::min({pa.x, pb.x, pc.x}) - kMargin ||
        p.x > std::max({pa.x, pb.x, pc.x}) + kMargin ||
        p.y < std::min({pa.y, pb.y, pc.y}) - kMargin ||
        p.y > std::max({pa.y, pb.y, pc.y}) + kMargin)
        return std::nullopt;
    const double area = cross(pa, pb, pc);
    if (area == 0) return std::nullopt;
    const double a = cross(pb, pc, p) / area, b = cross(pc, pa, p) / area,
                 c = cross(pa, pb, p) / area;
    constexpr double kOnEdge = -1e-9;
    if (a >= kOnEdge && b >= kOnEdge && c >= kOnEdge) return Barycentric{t, a, b, c};
    return std::nullopt;
}
}  // namespace

std::vector<Barycentric> locateAll(const Mesh& mesh, int x, int y) {
    std::vector<Barycentric> out;
    const glm::dvec2 p(x + 0.5, y + 0.5);
    for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t)
        if (auto b = inTriangle(mesh, t, p)) out.push_back(*b);
    return out;
}

std::optional<ColorInterval> primaryColorAt(const Mesh& mesh, int x, int y, bool flat,
                                            Interpolation how) {
    const std::vector<Barycentric> all = locateAll(mesh, x, y);
    if (all.empty()) return std::nullopt;
    ColorInterval out = interpolatedColor(mesh, all[0], flat, how);
    for (std::size_t i = 1; i < all.size(); ++i) {
        const ColorInterval other = interpolatedColor(mesh, all[i], flat, how);
        for (int c = 0; c < 4; ++c) out[c] = hull(out[c], other[c]);
    }
    return out;
}

bool onOuterEdge(const Mesh& mesh, int x, int y) {
    const std::vector<Barycentric> all = locateAll(mesh, x, y);
    constexpr double kOnEdge = 1e-9;
    return all.size() == 1 && std::min({all[0].a, all[0].b, all[0].c}) < kOnEdge;
}

std::optional<Barycentric> locate(const Mesh& mesh, int x, int y) {
    const glm::dvec2 p(x + 0.5, y + 0.5);
    for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t)
        if (auto b = inTriangle(mesh, t, p)) return b;
    return std::nullopt;
}

Barycentric dataWeights(const Mesh& mesh, const Barycentric& at, Interpolation how) {
    if (mesh.clipW.empty() || how == Interpolation::ScreenLinear) return at;
    const auto& tri = mesh.triangles[at.triangle];
    const double a = at.a / mesh.clipW[tri[0]], b = at.b / mesh.clipW[tri[1]],
                 c = at.c / mesh.clipW[tri[2]];
    const double sum = a + b + c;
    return {at.triangle, a / sum, b / sum, c / sum};
}

ColorInterval interpolatedColor(const Mesh& mesh, const Barycentric& bary, bool flat,
                                Interpolation how) {
    const auto& tri = mesh.triangles[bary.triangle];
    const Barycentric at = dataWeights(mesh, bary, how);
    const int provoking = mesh.provoking.empty() ? tri[2] : mesh.provoking[bary.triangle];
    ColorInterval out{};
    for (int ch = 0; ch < 4; ++ch) {
        if (flat) {
            out[ch] = Interval::byte(mesh.colors[provoking][ch]);
            continue;
        }
        const double v = (at.a * mesh.colors[tri[0]][ch] + at.b * mesh.colors[tri[1]][ch] +
                          at.c * mesh.colors[tri[2]][ch]) /
                         255.0;
        out[ch] = clamp01({v - kInterpolationSlack, v + kInterpolationSlack});
    }
    return out;
}

std::array<Interval, 3> interpolatedTexcoord(const Mesh& mesh, const Barycentric& bary,
                                             Interpolation how) {
    const auto& tri = mesh.triangles[bary.triangle];
    const Barycentric at = dataWeights(mesh, bary, how);
    const glm::dvec3 v = at.a * mesh.texcoords[tri[0]] + at.b * mesh.texcoords[tri[1]] +
                         at.c * mesh.texcoords[tri[2]];
    // The same floating-point evaluation as a color's, on coordinates of magnitude at most 1.
    std::array<Interval, 3> out;
    for (int i = 0; i < 3; ++i) out[i] = {v[i] - kInterpolationSlack, v[i] + kInterpolationSlack};
    return out;
}

Mesh gridMesh(int x0, int y0, int w, int h, int n,
              const std::vector<std::array<int, 4>>& vertexColors) {
    Mesh m;
    m.colors = vertexColors;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            m.positions.push_back({x0 + std::round(static_cast<double>(w) * i / n),
                                   y0 + std::round(static_cast<double>(h) * j / n)});
    auto v = [n](int i, int j) { return j * (n + 1) + i; };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            m.triangles.push_back({v(i, j), v(i + 1, j), v(i + 1, j + 1)});
            m.triangles.push_back({v(i, j), v(i + 1, j + 1), v(i, j + 1)});
        }
    return m;
}

std::vector<int> nearestTexels(double s, int size) {
    const double t = s * size;
    const int i = static_cast<int>(std::floor(t));
    std::vector<int> out = {i};
    if (t - i < kTexelTolerance) out.push_back(i - 1);
    if (i + 1 - t < kTexelTolerance) out.push_back(i + 1);
    for (int& k : out) k = std::clamp(k, 0, size - 1);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

std::vector<int> nearestTexels(Interval s, int size) {
    const int lo =
        std::clamp(static_cast<int>(std::floor(s.lo * size - kTexelTolerance)), 0, size - 1);
    const int hi =
        std::clamp(static_cast<int>(std::floor(s.hi * size + kTexelTolerance)), 0, size - 1);
    std::vector<int> out;
    for (int k = lo; k <= hi; ++k) out.push_back(k);
    return out;
}

}  // namespace glassay::reference::dot3
