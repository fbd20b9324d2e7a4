#include "reference/stencil/crossings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reference/stencil/triangle_scan.hpp"

namespace glassay::reference::stencil {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Enough pixels per band that the per-triangle overhead of a band stays small, few enough that
// a band's state (about 60 bytes a pixel) stays in cache and off fresh pages.
constexpr std::size_t kBandPixels = 2048;

// Per pixel of a band: the nearest scene fragment certainly covering it, and the two lowest
// depths any scene triangle might leave there.
struct DepthCandidates {
    std::vector<double> best, low1, low2;
    std::vector<int> bestId, low1Id;
    void reset(std::size_t n) {
        best.assign(n, kInf);
        low1.assign(n, kInf);
        low2.assign(n, kInf);
        bestId.assign(n, -1);
        low1Id.assign(n, -1);
    }
};

// Rows [y0, y0 + d.height) of sceneDepth into d (sized by the caller).
void sceneDepthRows(const std::vector<ScanTriangle>& scene, const RasterSettings& s, int y0,
                    DepthCandidates& k, SceneDepth& d) {
    const std::size_t n = static_cast<std::size_t>(d.width) * d.height;
    k.reset(n);
    for (std::size_t i = 0; i < scene.size(); ++i) {
        const ScanTriangle& t = scene[i];
        if (t.degenerate()) continue;
        const int id = static_cast<int>(i);
        const double tol = t.tolerance();
        const bool front = t.front();
        t.scanRows(s, y0, y0 + d.height, [&](int x, int y, double z, double dist) {
            if (s.depthClamp) z = std::clamp(z, 0.0, 1.0);
            const std::size_t p = static_cast<std::size_t>(y - y0) * d.width + x;
            // A culled triangle whose facing the GL might judge otherwise only matters as
            // a candidate; a back face of a closed mesh is behind its front faces anyway.
            const double lo = z - tol;
            if (lo < k.low1[p]) {
                k.low2[p] = k.low1[p];
                k.low1[p] = lo;
                k.low1Id[p] = id;
            } else if (lo < k.low2[p]) {
                k.low2[p] = lo;
            }
            if (front && dist >= s.edgeMargin && z < k.best[p]) {
                k.best[p] = z;
                k.bestId[p] = id;
            }
        });
    }
    d.low.resize(n);
    d.high.resize(n);
    d.visible.resize(n);
    d.clean.resize(n);
    for (std::size_t p = 0; p < n; ++p) {
        const int bestId = k.bestId[p];
        const double bestTol = bestId >= 0 ? scene[bestId].tolerance() : 0;
        // Without a triangle certainly covering it, the cleared depth 1 may remain.
        d.high[p] = bestId >= 0 ? k.best[p] + bestTol : 1.0;
        d.low[p] = std::min(k.low1[p], d.high[p]);
        d.visible[p] = bestId;
        const double others = k.low1Id[p] == bestId ? k.low2[p] : k.low1[p];
        d.clean[p] = bestId >= 0 && others > k.best[p] + bestTol;
    }
}

// Rows [y0, y0 + c.height) of countCrossings into c (sized by the caller), over `depth` of
// the same rows.
void countRows(const std::vector<ScanTriangle>& volumes, const std::vector<int>& twins,
               const SceneDepth& depth, const RasterSettings& s, int y0, Crossings& c) {
    const std::size_t n = static_cast<std::size_t>(c.width) * c.height;
    c.frontPass.assign(n, 0);
    c.backPass.assign(n, 0);
    c.frontFail.assign(n, 0);
    c.backFail.assign(n, 0);
    c.flags.assign(n, 0);
    for (std::size_t i = 0; i < volumes.size(); ++i) {
        const ScanTriangle& t = volumes[i];
        if (t.degenerate()) continue;
        const double tol = t.tolerance();
        const int twin = twins[i];
        auto& pass = t.front() ? c.frontPass : c.backPass;
        auto& fail = t.front() ? c.frontFail : c.backFail;
        t.scanRows(s, y0, y0 + c.height, [&](int x, int y, double z, double dist) {
            const std::size_t p = static_cast<std::size_t>(y - y0) * c.width + x;
            if (dist < s.edgeMargin) {
                c.flags[p] |= kEdge;
                return;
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
        });
    }
}

}  // namespace

double edgeMarginFor(int subpixelBits) {
    return std::ldexp(1.0, -std::max(subpixelBits, 0)) + std::ldexp(1.0, -8);
}

double depthTolerance(const HomogeneousTriangle& t, double edgeMargin) {
    return t.depth().gradient() * edgeMargin + std::ldexp(1.0, -20) * t.depthMagnitude;
}

SceneDepth sceneDepth(const ClipTriangles& scene, const RasterSettings& s) {
    SceneDepth d;
    d.width = s.width;
    d.height = s.height;
    DepthCandidates k;
    sceneDepthRows(prepareTriangles(scene, s), s, 0, k, d);
    return d;
}

Crossings countCrossings(const ClipTriangles& volumes, const SceneDepth& depth,
                         const RasterSettings& s) {
    Crossings c;
    c.width = s.width;
    c.height = s.height;
    countRows(prepareTriangles(volumes, s), volumes.twin, depth, s, 0, c);
    return c;
}

void crossingsByBand(const ClipTriangles& scene, const RasterSettings& sceneSettings,
                     const ClipTriangles& volumes, const RasterSettings& volumeSettings,
                     const std::function<void(const Crossings& c, int y0)>& band) {
    const std::vector<ScanTriangle> sceneTriangles = prepareTriangles(scene, sceneSettings);
    const std::vector<ScanTriangle> volumeTriangles = prepareTriangles(volumes, volumeSettings);
    const int w = sceneSettings.width, h = sceneSettings.height;
    const int rows = std::clamp(static_cast<int>(kBandPixels / std::max(w, 1)), 1, std::max(h, 1));
    DepthCandidates k;
    SceneDepth d;
    Crossings c;
    d.width = c.width = w;
    for (int y0 = 0; y0 < h; y0 += rows) {
        d.height = c.height = std::min(rows, h - y0);
        sceneDepthRows(sceneTriangles, sceneSettings, y0, k, d);
        countRows(volumeTriangles, volumes.twin, d, volumeSettings, y0, c);
        band(c, y0);
    }
}

}  // namespace glassay::reference::stencil
