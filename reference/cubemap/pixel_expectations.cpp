#include "reference/cubemap/pixel_expectations.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "reference/cubemap/face_selection.hpp"

namespace glassay::reference::cubemap {

namespace {

using Key = std::pair<std::pair<double, double>, std::pair<double, double>>;

Key edgeKey(glm::dvec2 a, glm::dvec2 b) {
    std::pair<double, double> p{a.x, a.y}, q{b.x, b.y};
    if (q < p) std::swap(p, q);
    return {p, q};
}

// A triangle's interpolation in window space: barycentrics, and the plane of each attribute.
struct Setup {
    const CubeTriangle* tri = nullptr;
    double area2 = 0;
    glm::dvec3 dAdx{0}, dAdy{0}, eps{0};
    // Perspective: the planes of coord / w (dNdx, dNdy) and of 1 / w (dDdx, dDdy).
    bool perspective = false;
    glm::dvec3 dNdx{0}, dNdy{0};
    double dDdx = 0, dDdy = 0;
    double extent = 0;                // the window's larger side, in pixels
    std::array<bool, 3> outerEdge{};  // edge k joins vertices k and k + 1
    std::array<double, 3> edgeLength{};
};

Setup setUp(const CubeTriangle& t, int width, int height, const SamplePrecision& p,
            const std::map<Key, int>& edgeUse) {
    Setup s{};
    s.tri = &t;
    s.area2 = 0;
    s.extent = std::max(width, height);
    const glm::dvec2 a = t.v[0].window, b = t.v[1].window, c = t.v[2].window;
    s.area2 = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    for (int k = 0; k < 3; ++k) {
        const glm::dvec2 p0 = t.v[k].window, p1 = t.v[(k + 1) % 3].window;
        s.outerEdge[k] = edgeUse.at(edgeKey(p0, p1)) < 2;
        s.edgeLength[k] = std::hypot(p1.x - p0.x, p1.y - p0.y);
    }
    if (s.area2 == 0) return s;
    auto plane = [&](double fa, double fb, double fc, double& dx, double& dy) {
        dx = ((fb - fa) * (c.y - a.y) - (fc - fa) * (b.y - a.y)) / s.area2;
        dy = ((fc - fa) * (b.x - a.x) - (fb - fa) * (c.x - a.x)) / s.area2;
    };
    s.perspective = t.v[0].w != 1 || t.v[1].w != 1 || t.v[2].w != 1;
    if (s.perspective) {
        plane(1 / t.v[0].w, 1 / t.v[1].w, 1 / t.v[2].w, s.dDdx, s.dDdy);
        for (int comp = 0; comp < 3; ++comp)
            plane(t.v[0].coord[comp] / t.v[0].w, t.v[1].coord[comp] / t.v[1].w,
                  t.v[2].coord[comp] / t.v[2].w, s.dNdx[comp], s.dNdy[comp]);
    }
    for (int comp = 0; comp < 3; ++comp) {
        const double fa = t.v[0].coord[comp], fb = t.v[1].coord[comp], fc = t.v[2].coord[comp];
        s.dAdx[comp] = ((fb - fa) * (c.y - a.y) - (fc - fa) * (b.y - a.y)) / s.area2;
        s.dAdy[comp] = ((fc - fa) * (b.x - a.x) - (fb - fa) * (c.x - a.x)) / s.area2;
        const double grad = std::abs(s.dAdx[comp]) + std::abs(s.dAdy[comp]);
        const double mag = std::max({std::abs(fa), std::abs(fb), std::abs(fc)});
        // Snapping every vertex by up to one quantum in x and y moves the value at a fixed pixel
        // by at most 2 quanta of gradient; float evaluation of a plane a0 + x dA/dx + y dA/dy
        // anywhere in the window costs `relative` of the largest term.
        s.eps[comp] =
            grad * 2 * p.positionQuantum + p.relative * (mag + grad * std::max(width, height));
    }
    return s;
}

// Barycentric weights of point q (weight k belongs to vertex k).
glm::dvec3 barycentric(const Setup& s, glm::dvec2 q) {
    const auto& v = s.tri->v;
    auto edge = [&](int i, int j) {
        const glm::dvec2 a = v[i].window, b = v[j].window;
        return ((b.x - a.x) * (q.y - a.y) - (q.x - a.x) * (b.y - a.y)) / s.area2;
    };
    return {edge(1, 2), edge(2, 0), edge(0, 1)};
}

// Distance in pixels from q to the edge opposite vertex k, from its weight: w * 2A / |edge|.
double edgeDistance(const Setup& s, const glm::dvec3& w, int opposite) {
    const int edge = (opposite + 1) % 3;  // edge (k+1, k+2) is opposite vertex k
    return w[opposite] * std::abs(s.area2) / s.edgeLength[edge];
}

void fill(PixelExpect& px, const Setup& s, const glm::dvec3& w, int baseSize,
          const SamplePrecision& p) {
    const auto& v = s.tri->v;
    px.covered = true;
    px.level = s.tri->level;
    px.group = s.tri->group;
    px.eps = s.eps;
    if (!s.perspective) {
        px.direction = w[0] * v[0].coord + w[1] * v[1].coord + w[2] * v[2].coord;
    } else {
        // Equation 3.8: (a fa/wa + b fb/wb + c fc/wc) / (a/wa + b/wb + c/wc). Its gradient at
        // this pixel, (dN - f dD) / D, replaces the plane's in the snapping bound; the division
        // costs `relative` once more.
        const double d = w[0] / v[0].w + w[1] / v[1].w + w[2] / v[2].w;
        const glm::dvec3 n =
            w[0] * v[0].coord / v[0].w + w[1] * v[1].coord / v[1].w + w[2] * v[2].coord / v[2].w;
        px.direction = n / d;
        for (int comp = 0; comp < 3; ++comp) {
            const double gx = (s.dNdx[comp] - px.direction[comp] * s.dDdx) / d;
            const double gy = (s.dNdy[comp] - px.direction[comp] * s.dDdy) / d;
            const double mag = std::max({std::abs(v[0].coord[comp]), std::abs(v[1].coord[comp]),
                                         std::abs(v[2].coord[comp])});
            px.eps[comp] = (std::abs(gx) + std::abs(gy)) * 2 * p.positionQuantum +
                           2 * p.relative * (mag + (std::abs(gx) + std::abs(gy)) * s.extent);
        }
    }
    px.tableFace = selectFace(px.direction);
    px.size = std::max(1, baseSize >> px.level);
    px.allowed = allowedSamples(px.direction, s.eps, px.size, p.relative);
    px.tie = px.allowed.count > 1;
}

}  // namespace

PixelExpectations expectPixels(int width, int height, std::span<const CubeTriangle> triangles,
                               int baseSize, const SamplePrecision& precision) {
    PixelExpectations out{width, height, std::vector<PixelExpect>(size_t(width) * height)};
    std::map<Key, int> edgeUse;
    for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k) ++edgeUse[edgeKey(t.v[k].window, t.v[(k + 1) % 3].window)];
    // Coverage may differ from the exact triangle by the snapping of its vertices.
    const double margin = 2 * precision.positionQuantum;
    std::vector<bool> claimed(out.pixels.size(), false);
    for (const auto& t : triangles) {
        const Setup s = setUp(t, width, height, precision, edgeUse);
        if (s.area2 == 0) continue;
        double x0 = width, x1 = 0, y0 = height, y1 = 0;
        for (const auto& v : t.v) {
            x0 = std::min(x0, v.window.x), x1 = std::max(x1, v.window.x);
            y0 = std::min(y0, v.window.y), y1 = std::max(y1, v.window.y);
        }
        const int xa = std::max(0, int(std::floor(x0 - 1))), xb = std::min(width - 1, int(x1 + 1));
        const int ya = std::max(0, int(std::floor(y0 - 1))), yb = std::min(height - 1, int(y1 + 1));
        for (int y = ya; y <= yb; ++y) {
            for (int x = xa; x <= xb; ++x) {
                const size_t idx = size_t(y) * width + x;
                if (claimed[idx]) continue;
                const glm::dvec3 w = barycentric(s, {x + 0.5, y + 0.5});
                bool inside = true, nearOuter = false, withinMargin = true;
                for (int k = 0; k < 3; ++k) {
                    const double d = edgeDistance(s, w, k);
                    inside = inside && d >= 0;
                    withinMargin = withinMargin && d >= -margin;
                    nearOuter = nearOuter || (s.outerEdge[(k + 1) % 3] && d < margin);
                }
                if (!withinMargin) continue;
                PixelExpect& px = out.pixels[idx];
                if (inside) {
                    claimed[idx] = true;
                    fill(px, s, w, baseSize, precision);
                    px.mayBeEmpty = nearOuter;
                } else if (!px.covered) {
                    // Just outside: the GL may cover it, with the plane extended to it.
                    fill(px, s, w, baseSize, precision);
                    px.mayBeEmpty = true;
                }
            }
        }
    }
    return out;
}

}  // namespace glassay::reference::cubemap
