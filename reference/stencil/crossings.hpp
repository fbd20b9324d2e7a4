#pragma once
// Per pixel centre: the scene depth the GL stores, and the shadow-volume triangles the eye ray
// crosses in front of it (depth test LESS passes) and behind it (fails), by facing. Pixels where
// the answer depends on rasterization details the spec leaves open are flagged, not guessed:
//  - edge: the centre lies within `edgeMargin` pixels of a volume triangle's edge, or of the line
//    where it meets the near or far plane: the GL snaps vertices to its subpixel grid (glspec21
//    3.5.1, SUBPIXEL_BITS in table 6.34) and computes in float, so coverage there is open;
//  - depth: a volume fragment's depth lies within the error bound of the scene depth.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "reference/stencil/homogeneous_triangle.hpp"
#include "reference/stencil/shadow_scene.hpp"

namespace glassay::reference::stencil {

struct RasterSettings {
    int width = 0, height = 0;
    double edgeMargin = 0;    // pixels, see edgeMarginFor
    bool depthClamp = false;  // ARB_depth_clamp: no near/far clipping, depth clamped to [0, 1]
    bool frontFaceCcw = true;
};

// Vertices land on a grid of 2^-SUBPIXEL_BITS pixels, so an edge moves by at most
// sqrt(2)/2 * 2^-bits; float arithmetic on clip coordinates of up to ~2^13 pixels (the guard
// band) adds at most 2^-23 * 2^13 = 2^-10 pixels; 2^-8 covers both with room for clipping's new
// vertices. Margin = 2^-bits + 2^-8 pixels.
double edgeMarginFor(int subpixelBits);

// Bound on the difference between the GL's depth for a fragment of `t` and the exact plane: the
// vertex snap moves the plane by |grad z| * margin; float interpolation and the 24-bit
// conversion add 2^-20 (16 units of a 24-bit buffer) per unit of depth magnitude.
double depthTolerance(const HomogeneousTriangle& t, double edgeMargin);

// What the scene pass leaves in the depth buffer, drawn with back faces culled. (A band of
// crossingsByBand holds `height` rows from its first.)
struct SceneDepth {
    int width = 0, height = 0;
    std::vector<double> low, high;    // the stored depth lies in [low, high]
    std::vector<int> visible;         // the scene triangle certainly in front, or -1
    std::vector<std::uint8_t> clean;  // no other triangle could have won the depth test
};
SceneDepth sceneDepth(const ClipTriangles& scene, const RasterSettings& s);

enum PixelFlag : std::uint8_t { kEdge = 1, kDepthAmbiguous = 2 };

struct Crossings {
    int width = 0, height = 0;
    // Per pixel: volume fragments by facing that pass / fail the depth test LESS.
    std::vector<std::uint16_t> frontPass, backPass, frontFail, backFail;
    std::vector<std::uint8_t> flags;  // PixelFlag bits
    std::size_t pixelCount() const { return flags.size(); }
};
Crossings countCrossings(const ClipTriangles& volumes, const SceneDepth& depth,
                         const RasterSettings& s);

// sceneDepth and countCrossings a band of rows at a time, equal to them pixel for pixel: calls
// band(c, y0) with the crossings of rows [y0, y0 + c.height), bottom to top. The per-pixel
// state then stays a few pages, reused from band to band: fresh pages cost more than the
// counting itself (about 20 us each on the 2-core CI machine).
void crossingsByBand(const ClipTriangles& scene, const RasterSettings& sceneSettings,
                     const ClipTriangles& volumes, const RasterSettings& volumeSettings,
                     const std::function<void(const Crossings& c, int y0)>& band);

}  // namespace glassay::reference::stencil
