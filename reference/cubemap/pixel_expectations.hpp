#pragma once
// What every pixel of a drawing with per-vertex cube coordinates must sample: the (s t r) each
// pixel center interpolates from its triangle's vertices (equation 3.8 of glspec21 3.5.1: linear in
// window coordinates where every clip w is 1, perspective-correct otherwise), the face table 3.19
// selects for it and the faces and texels allowed within the precision bound.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "reference/cubemap/sample_bounds.hpp"

namespace glassay::reference::cubemap {

struct CubeVertex {
    glm::dvec2 window;  // window coordinates in pixels
    glm::dvec3 coord;   // (s t r): given, or generated per vertex by texgen
    double w = 1;       // clip w: attributes interpolate perspective-correctly (glspec21 3.5.1)
};

struct CubeTriangle {
    std::array<CubeVertex, 3> v;
    int level = 0;   // the mip level the drawing forces (BASE_LEVEL = MAX_LEVEL)
    int group = -1;  // a tile of the scene; tie tiles report their face per group
};

// A pixel's interpolated direction and how far the GL's may be from it, per component.
struct CubeSample {
    glm::dvec3 direction{0};
    glm::dvec3 eps{0};
};

// One pixel's expectation, packed into 20 bytes: a drawing holds one per pixel and the analysis
// reads them all, so their size is what the reference and the analysis pay in memory traffic.
// The allowed texels lie in PixelExpectations::ranges; the direction is recomputed on demand
// (PixelExpectations::sample), since only the edge filters and the messages need it.
struct PixelExpect {
    std::int32_t triangle = -1;   // the triangle whose plane the pixel takes
    std::int32_t firstRange = 0;  // its allowed texels: ranges[firstRange, + rangeCount)
    std::int32_t group = -1;
    std::int8_t tableFace = -1;  // the face table 3.19 selects for the reference direction
    std::int8_t level = 0;
    std::uint8_t rangeCount = 0;  // faces whose major axis lies inside the bound
    bool covered = false;
    bool mayBeEmpty = false;  // within the snapping bound of an outer edge: coverage may differ
    bool tie = false;         // more than one face is allowed
};

// A triangle's interpolation in window space: barycentrics, and the plane of each attribute.
struct TriangleSetup {
    CubeTriangle tri;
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

struct PixelExpectations {
    int width = 0, height = 0;
    int baseSize = 1;
    SamplePrecision precision;
    std::vector<PixelExpect> pixels;  // row 0 at the bottom
    std::vector<TexelRange> ranges;   // what PixelExpect::firstRange indexes
    std::vector<TriangleSetup> setups;
    // Where the direction is computed per fragment rather than interpolated (expectPixels with a
    // SampleFunction): every covered pixel's sample, row 0 at the bottom; empty otherwise.
    std::vector<CubeSample> computed;

    const PixelExpect& at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
    AllowedView allowed(const PixelExpect& p) const {
        return {std::span(ranges).subspan(size_t(p.firstRange), p.rangeCount)};
    }
    int size(const PixelExpect& p) const { return std::max(1, baseSize >> p.level); }
    // The covered pixel (x, y)'s direction and bound, exactly as its expectation was made.
    CubeSample sample(int x, int y) const;
};

// Inline, like the rest of what analysis/ reads: it links no reference/ code.
// Barycentric weights of the center of pixel (x, y) (weight k belongs to vertex k).
inline glm::dvec3 barycentric(const TriangleSetup& s, int x, int y) {
    const glm::dvec2 q{x + 0.5, y + 0.5};
    const auto& v = s.tri.v;
    auto edge = [&](int i, int j) {
        const glm::dvec2 a = v[i].window, b = v[j].window;
        return ((b.x - a.x) * (q.y - a.y) - (q.x - a.x) * (b.y - a.y)) / s.area2;
    };
    return {edge(1, 2), edge(2, 0), edge(0, 1)};
}

// Equation 3.8: (a fa/wa + b fb/wb + c fc/wc) / (a/wa + b/wb + c/wc), or plain barycentric
// interpolation where every w is 1. `d` receives the denominator.
inline glm::dvec3 interpolate(const TriangleSetup& s, const glm::dvec3& w, double& d) {
    const auto& v = s.tri.v;
    if (!s.perspective) return w[0] * v[0].coord + w[1] * v[1].coord + w[2] * v[2].coord;
    d = w[0] / v[0].w + w[1] / v[1].w + w[2] / v[2].w;
    const glm::dvec3 n =
        w[0] * v[0].coord / v[0].w + w[1] * v[1].coord / v[1].w + w[2] * v[2].coord / v[2].w;
    return n / d;
}

// The direction at barycentric weights w of s and its bound. Under perspective the gradient of
// equation 3.8 at this pixel, (dN - f dD) / D, replaces the plane's in the snapping bound (the
// plane's is the triangle's mean gradient, below the local one where the drawing is compressed);
// the division costs `relative` once more.
inline CubeSample sampleAt(const TriangleSetup& s, const SamplePrecision& p, const glm::dvec3& w) {
    double d = 1;
    CubeSample out{interpolate(s, w, d), s.eps};
    if (!s.perspective) return out;
    const auto& v = s.tri.v;
    for (int comp = 0; comp < 3; ++comp) {
        const double gx = (s.dNdx[comp] - out.direction[comp] * s.dDdx) / d;
        const double gy = (s.dNdy[comp] - out.direction[comp] * s.dDdy) / d;
        const double mag = std::max(
            {std::abs(v[0].coord[comp]), std::abs(v[1].coord[comp]), std::abs(v[2].coord[comp])});
        out.eps[comp] = (std::abs(gx) + std::abs(gy)) * 2 * p.positionQuantum +
                        2 * p.relative * (mag + (std::abs(gx) + std::abs(gy)) * s.extent);
    }
    return out;
}

inline CubeSample PixelExpectations::sample(int x, int y) const {
    if (!computed.empty()) return computed[static_cast<size_t>(y) * width + x];
    const TriangleSetup& s = setups[size_t(at(x, y).triangle)];
    return sampleAt(s, precision, barycentric(s, x, y));
}

// baseSize: texels on a side of level 0 (level L has max(1, floor(baseSize / 2^L)); glspec21
// 3.8.8).
PixelExpectations expectPixels(int width, int height, std::span<const CubeTriangle> triangles,
                               int baseSize, const SamplePrecision& precision);

// The same coverage, but each pixel's direction and bound come from `sampleOf` (the triangle's
// index and setup, the pixel's barycentric weights): a direction a fragment shader computes from
// interpolated attributes, the triangles' coord being one of them. The samples are kept in
// PixelExpectations::computed.
using SampleFunction =
    std::function<CubeSample(int triangle, const TriangleSetup&, const glm::dvec3& weights)>;
PixelExpectations expectPixels(int width, int height, std::span<const CubeTriangle> triangles,
                               int baseSize, const SamplePrecision& precision,
                               const SampleFunction& sampleOf);

// A triangle's interpolation planes and bound alone (no coverage): for a second attribute of the
// triangles expectPixels covers, interpolated with the same window positions and clip w.
TriangleSetup interpolationSetup(const CubeTriangle& t, int width, int height,
                                 const SamplePrecision& precision);

}  // namespace glassay::reference::cubemap
