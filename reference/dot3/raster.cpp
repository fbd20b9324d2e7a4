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

std::optional<ColorInterval> primaryColorAt(const Mesh& mesh, int x, int y, bool flat) {
    const std::vector<Barycentric> all = locateAll(mesh, x, y);
    if (all.empty()) return std::nullopt;
    ColorInterval out = interpolatedColor(mesh, all[0], flat);
    for (std::size_t i = 1; i < all.size(); ++i) {
        const ColorInterval other = interpolatedColor(mesh, all[i], flat);
        for (int c = 0; c < 4; ++c) out[c] = hull(out[c], other[c]);
    }
    return out;
}

std::optional<Barycentric> locate(const Mesh& mesh, int x, int y) {
    const glm::dvec2 p(x + 0.5, y + 0.5);
    for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t)
        if (auto b = inTriangle(mesh, t, p)) return b;
    return std::nullopt;
}

ColorInterval interpolatedColor(const Mesh& mesh, const Barycentric& at, bool flat) {
    const auto& tri = mesh.triangles[at.triangle];
    ColorInterval out{};
    for (int ch = 0; ch < 4; ++ch) {
        if (flat) {
            out[ch] = Interval::byte(mesh.colors[tri[2]][ch]);
            continue;
        }
        const double v = (at.a * mesh.colors[tri[0]][ch] + at.b * mesh.colors[tri[1]][ch] +
                          at.c * mesh.colors[tri[2]][ch]) /
                         255.0;
        out[ch] = clamp01({v - kInterpolationSlack, v + kInterpolationSlack});
    }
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

}  // namespace glassay::reference::dot3
