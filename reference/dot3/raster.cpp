#include "reference/dot3/raster.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "reference/dot3/precision.hpp"

namespace glassay::reference::dot3 {

namespace {
double cross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// The barycentric coordinates of p in triangle t of signed double area `area`.
Barycentric barycentric(const Mesh& mesh, int t, glm::dvec2 p, double area) {
    const auto& tri = mesh.triangles[t];
    const glm::dvec2 pa = mesh.positions[tri[0]], pb = mesh.positions[tri[1]],
                     pc = mesh.positions[tri[2]];
    return {t, cross(pb, pc, p) / area, cross(pc, pa, p) / area, cross(pa, pb, p) / area};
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
    const Barycentric at = barycentric(mesh, t, p, area);
    constexpr double kOnEdge = -1e-9;
    if (at.a >= kOnEdge && at.b >= kOnEdge && at.c >= kOnEdge) return at;
    return std::nullopt;
}

// The center of pixel (x, y), where the GL samples (3.5.1).
glm::dvec2 center(int x, int y) {
    return {x + 0.5, y + 0.5};
}
}  // namespace

std::vector<Barycentric> locateAll(const Mesh& mesh, int x, int y) {
    std::vector<Barycentric> out;
    const glm::dvec2 p = center(x, y);
    for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t)
        if (auto b = inTriangle(mesh, t, p)) out.push_back(*b);
    return out;
}

std::optional<ColorInterval> primaryColorOf(const Mesh& mesh, std::span<const Barycentric> all,
                                            bool flat, Interpolation how) {
    if (all.empty()) return std::nullopt;
    ColorInterval out = interpolatedColor(mesh, all[0], flat, how);
    for (std::size_t i = 1; i < all.size(); ++i) {
        const ColorInterval other = interpolatedColor(mesh, all[i], flat, how);
        for (int c = 0; c < 4; ++c) out[c] = hull(out[c], other[c]);
    }
    return out;
}

std::optional<ColorInterval> primaryColorAt(const Mesh& mesh, int x, int y, bool flat,
                                            Interpolation how) {
    return primaryColorOf(mesh, locateAll(mesh, x, y), flat, how);
}

namespace {
bool onOuterEdgeOf(std::span<const Barycentric> all) {
    constexpr double kOnEdge = 1e-9;
    return all.size() == 1 && std::min({all[0].a, all[0].b, all[0].c}) < kOnEdge;
}
}  // namespace

bool onOuterEdge(const Mesh& mesh, int x, int y) {
    return onOuterEdgeOf(locateAll(mesh, x, y));
}

void Located::spill(const Barycentric& b) {
    if (spill_.empty()) spill_.assign(inline_.begin(), inline_.end());
    spill_.push_back(b);
}

MeshIndex::MeshIndex(const Mesh& mesh, int x0, int y0, int width, int height)
    : mesh_(mesh), x0_(x0), y0_(y0), width_(width), height_(height) {
    struct Hit {
        int pixel, triangle;
    };
    std::vector<Hit> found;
    found.reserve(static_cast<std::size_t>(width) * height * 5 / 4);  // most pixels hold one
    // A pixel range a little wider than the box: inTriangle makes the exact decision.
    auto range = [](double lo, double hi, int origin, int n) {
        const double a = std::clamp(std::floor(lo) - 1.0 - origin, 0.0, static_cast<double>(n));
        const double b = std::clamp(std::ceil(hi) + 1.0 - origin, -1.0, n - 1.0);
        return std::pair<int, int>{static_cast<int>(a), static_cast<int>(b)};
    };
    for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
        const auto& tri = mesh.triangles[t];
        const glm::dvec2 pa = mesh.positions[tri[0]], pb = mesh.positions[tri[1]],
                         pc = mesh.positions[tri[2]];
        const auto [xa, xb] =
            range(std::min({pa.x, pb.x, pc.x}), std::max({pa.x, pb.x, pc.x}), x0, width);
        const auto [ya, yb] =
            range(std::min({pa.y, pb.y, pc.y}), std::max({pa.y, pb.y, pc.y}), y0, height);
        // inTriangle's tests in the same order, the box's per row and per column instead of
        // per pixel: the same decisions.
        constexpr double kMargin = 1e-6, kOnEdge = -1e-9;
        const double xlo = std::min({pa.x, pb.x, pc.x}) - kMargin,
                     xhi = std::max({pa.x, pb.x, pc.x}) + kMargin,
                     ylo = std::min({pa.y, pb.y, pc.y}) - kMargin,
                     yhi = std::max({pa.y, pb.y, pc.y}) + kMargin;
        const double area = cross(pa, pb, pc);
        if (area == 0) continue;
        for (int j = ya; j <= yb; ++j) {
            const double py = center(0, y0 + j).y;
            if (py < ylo || py > yhi) continue;
            for (int i = xa; i <= xb; ++i) {
                const glm::dvec2 p = center(x0 + i, y0 + j);
                if (p.x < xlo || p.x > xhi) continue;
                const Barycentric at = barycentric(mesh, t, p, area);
                if (at.a >= kOnEdge && at.b >= kOnEdge && at.c >= kOnEdge)
                    found.push_back({j * width + i, t});
            }
        }
    }
    // Grouped by pixel, each pixel's triangles in mesh order as locateAll lists them (a stable
    // counting sort: `found` is in triangle order).
    start_.assign(static_cast<std::size_t>(width) * height + 1, 0);
    for (const Hit& h : found) ++start_[h.pixel + 1];
    for (std::size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
    triangles_.resize(found.size());
    for (const Hit& h : found) triangles_[start_[h.pixel]++] = h.triangle;
    // Each start_[p] now holds where pixel p + 1 begins: shift back by one.
    for (std::size_t k = start_.size() - 1; k > 0; --k) start_[k] = start_[k - 1];
    start_[0] = 0;
    area_.reserve(mesh.triangles.size());
    for (const auto& tri : mesh.triangles)
        area_.push_back(
            cross(mesh.positions[tri[0]], mesh.positions[tri[1]], mesh.positions[tri[2]]));
}

Located MeshIndex::all(int x, int y) const {
    const int i = x - x0_, j = y - y0_;
    if (i < 0 || i >= width_ || j < 0 || j >= height_)
        throw std::out_of_range("pixel outside the mesh index");
    const int k = j * width_ + i;
    Located out;
    for (int n = start_[k]; n < start_[k + 1]; ++n)
        // inTriangle accepted the pair when the index was built: only its coordinates remain.
        out.push_back(barycentric(mesh_, triangles_[n], center(x, y), area_[triangles_[n]]));
    return out;
}

std::optional<Barycentric> MeshIndex::locate(int x, int y) const {
    const Located a = all(x, y);
    if (a.empty()) return std::nullopt;
    return a[0];
}

std::optional<ColorInterval> MeshIndex::primaryColorAt(int x, int y, bool flat,
                                                       Interpolation how) const {
    return primaryColorOf(mesh_, all(x, y), flat, how);
}

bool MeshIndex::onOuterEdge(int x, int y) const {
    return onOuterEdgeOf(all(x, y));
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
        out[ch] = clamp01(Interval{v - kInterpolationSlack, v + kInterpolationSlack});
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

namespace {
std::vector<int> texels(TexelRange r) {
    std::vector<int> out;
    for (int k = r.lo; k <= r.hi; ++k) out.push_back(k);
    return out;
}
}  // namespace

std::vector<int> nearestTexels(double s, int size) {
    return texels(nearestTexelRange(s, size));
}

std::vector<int> nearestTexels(Interval s, int size) {
    return texels(nearestTexelRange(s, size));
}

}  // namespace glassay::reference::dot3
