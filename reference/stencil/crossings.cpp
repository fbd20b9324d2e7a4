#include "reference/stencil/crossings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glassay::reference::stencil {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Signed distance in pixels from the centre to the boundary of the part of `t` the GL
// rasterizes: the three edges and, without depth clamp, the near and far clip lines.
struct Coverage {
    const HomogeneousTriangle& t;
    bool clipsDepth;
    double depthGradient;
    double distance(double x, double y, double z) const {
        const auto& e = t.edges();
        double d = std::min({e[0].at(x, y), e[1].at(x, y), e[2].at(x, y)});
        if (clipsDepth && depthGradient > 0)
            d = std::min({d, z / depthGradient, (1 - z) / depthGradient});
        return d;
    }
};

}  // namespace

double edgeMarginFor(int subpixelBits) {
    return std::ldexp(1.0, -std::max(subpixelBits, 0)) + std::ldexp(1.0, -8);
}

double depthTolerance(const HomogeneousTriangle& t, double edgeMargin) {
    return t.depth().gradient() * edgeMargin + std::ldexp(1.0, -20) * t.depthMagnitude;
}

SceneDepth sceneDepth(const ClipTriangles& scene, const RasterSettings& s) {
    const std::size_t n = static_cast<std::size_t>(s.width) * s.height;
    SceneDepth d;
    d.width = s.width;
    d.height = s.height;
    std::vector<double> best(n, kInf), bestTol(n, 0), low1(n, kInf), low2(n, kInf);
    std::vector<int> bestId(n, -1), low1Id(n, -1);
    for (std::size_t i = 0; i < scene.size(); ++i) {
        const HomogeneousTriangle t(&scene.vertices[3 * i], s.width, s.height);
        if (t.degenerate()) continue;
        const bool front = (t.determinant() > 0) == s.frontFaceCcw;
        const Coverage cov{t, !s.depthClamp, t.depth().gradient()};
        const double tol = depthTolerance(t, s.edgeMargin);
        for (int y = t.y0; y <= t.y1; ++y) {
            for (int x = t.x0; x <= t.x1; ++x) {
                const double px = x + 0.5, py = y + 0.5;
                double z = t.depth().at(px, py);
                const double dist = cov.distance(px, py, z);
                if (dist <= -s.edgeMargin) continue;
                if (s.depthClamp) z = std::clamp(z, 0.0, 1.0);
                const std::size_t p = static_cast<std::size_t>(y) * s.width + x;
                // A culled triangle whose facing the GL might judge otherwise only matters as
                // a candidate; a back face of a closed mesh is behind its front faces anyway.
                const double lo = z - tol;
                if (lo < low1[p]) {
                    low2[p] = low1[p];
                    low1[p] = lo;
                    low1Id[p] = static_cast<int>(i);
                } else if (lo < low2[p]) {
                    low2[p] = lo;
                }
                if (front && dist >= s.edgeMargin && z < best[p]) {
                    best[p] = z;
                    bestTol[p] = tol;
                    bestId[p] = static_cast<int>(i);
                }
            }
        }
    }
    d.low.resize(n);
    d.high.resize(n);
    d.visible.resize(n);
    d.clean.resize(n);
    for (std::size_t p = 0; p < n; ++p) {
        // Without a triangle certainly covering it, the cleared depth 1 may remain.
        d.high[p] = bestId[p] >= 0 ? best[p] + bestTol[p] : 1.0;
        d.low[p] = std::min(low1[p], d.high[p]);
        d.visible[p] = bestId[p];
        const double others = low1Id[p] == bestId[p] ? low2[p] : low1[p];
        d.clean[p] = bestId[p] >= 0 && others > best[p] + bestTol[p];
    }
    return d;
}

Crossings countCrossings(const ClipTriangles& volumes, const SceneDepth& depth,
                         const RasterSettings& s) {
    const std::size_t n = static_cast<std::size_t>(s.width) * s.height;
    Crossings c;
    c.width = s.width;
    c.height = s.height;
    c.frontPass.assign(n, 0);
    c.backPass.assign(n, 0);
    c.frontFail.assign(n, 0);
    c.backFail.assign(n, 0);
    c.flags.assign(n, 0);
    for (std::size_t i = 0; i < volumes.size(); ++i) {
        const HomogeneousTriangle t(&volumes.vertices[3 * i], s.width, s.height);
        if (t.degenerate()) continue;
        const bool front = (t.determinant() > 0) == s.frontFaceCcw;
        const Coverage cov{t, !s.depthClamp, t.depth().gradient()};
        const double tol = depthTolerance(t, s.edgeMargin);
        const int twin = volumes.twin[i];
        auto& pass = front ? c.frontPass : c.backPass;
        auto& fail = front ? c.frontFail : c.backFail;
        for (int y = t.y0; y <= t.y1; ++y) {
            for (int x = t.x0; x <= t.x1; ++x) {
                const double px = x + 0.5, py = y + 0.5;
                double z = t.depth().at(px, py);
                const double dist = cov.distance(px, py, z);
                if (dist <= -s.edgeMargin) continue;
                const std::size_t p = static_cast<std::size_t>(y) * s.width + x;
                if (dist < s.edgeMargin) {
                    c.flags[p] |= kEdge;
                    continue;
                }
                if (s.depthClamp) z = std::clamp(z, 0.0, 1.0);
                if (twin >= 0 && twin == depth.visible[p]) {
                    // Bit-identical to the stored fragment: equal depth, LESS fails.
                    if (depth.clean[p])
                        ++fail[p];
                    else
                        c.flags[p] |= kDepthAmbiguous;
                } else if (z + tol < depth.low[p]) {
                    ++pass[p];
                } else if (z - tol > depth.high[p]) {
                    ++fail[p];
                } else {
                    c.flags[p] |= kDepthAmbiguous;
                }
            }
        }
    }
    return c;
}

}  // namespace glassay::reference::stencil
