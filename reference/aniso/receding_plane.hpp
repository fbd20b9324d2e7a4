#pragma once
// A plane receding to a horizon above the framebuffer, seen in perspective: the footprint of a
// pixel grows and stretches from the bottom row to the top, so one image holds every degree of
// anisotropy between 1 and `topRatio`. The window-to-texel mapping is a homography with no yaw:
//
//   u = scale * (x - centreX) / (horizonY - y) + u0,   v = scale * depth / (horizonY - y) + v0
//
// so Px = scale / (horizonY - y), Py = Px * sqrt((x - centreX)^2 + depth^2) / (horizonY - y)
// (EXT_texture_filter_anisotropic 3.8.5), and the footprint's ratio Py / Px depends on the pixel
// only through the geometry: it is known exactly, without measuring anything.
//
// The texture on it is a sum of a grating across the plane and a row pattern along it:
// texel(i, j) = grating[i] + rows[j]. The grating is what a sharp filter keeps along the minor
// axis; the rows alternate +a, -a and average to exactly zero over any two texels, so wherever
// the footprint spans a few texels along v the ideal is flat there and every bit of the row
// pattern a filter lets through is aliasing. Sliding the plane one texel along v negates the row
// pattern and leaves the grating: that separates the two in the filtered images.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/image.hpp"
#include "reference/aniso/mip_chain.hpp"

namespace glassay::reference::aniso {

struct RecedingPlane {
    double horizonY = 0, centreX = 0, scale = 1, depth = 1;
    double u0 = 0, v0 = 0;  // texel offsets (a fixed, non-integer origin)

    // A plane for a width x height framebuffer whose footprint ratio is 1 at the bottom centre
    // and `topRatio` at the top centre, with Px = topMinor texels per pixel at the top.
    static RecedingPlane forFramebuffer(int width, int height, double topRatio, double topMinor);

    // (u, v) in base-level texels at window (x, y), the plane slid `slide` texels along v.
    glm::dvec2 at(double x, double y, double slide = 0) const;
    // The homogeneous form GL interpolates: (u * w, v * w, w) with w = horizonY - y, all three
    // affine in (x, y) (glspec21 3.8.8 divides s and t by q per fragment).
    glm::dvec3 homogeneous(double x, double y, double slide = 0) const;
    double minorAt(double x, double y) const;  // Px
    double ratioAt(double x, double y) const;  // Py / Px, at least 1 below the horizon
};

// The texture: grating[i] + rows[j], both integers, no clamping (every texel in 1..254).
struct GratingAndRows {
    std::vector<int> grating;  // by column i, period `period` texels
    std::vector<int> rows;     // by row j: +rowAmplitude on even rows, -rowAmplitude on odd
    int size = 0;
};

GratingAndRows gratingAndRows(int size, int period, int gratingAmplitude, int rowAmplitude);

// Level 0 texel for texel; the other levels box-filtered from it (the rows cancel exactly from
// level 1 on), as a careful application builds its mipmap.
MipChain mipChainOf(const GratingAndRows& t);

// The ideal image (channel 0, texel units 0..255) of the plane slid `slide` texels along v:
// each pixel's box integrated over the continuous texture that bilinear reconstruction of level
// 0 defines (glspec21 eq. 3.26, REPEAT). Because the texture is a sum of a function of u and a
// function of v and u is affine along a row, the integral along x is exact (the antiderivative
// of the piecewise-linear reconstruction); along y it is the mean over kStrips strips, each
// exact in v as if v were affine across it. v's curvature across one strip changes a strip's
// weights by at most 2 / (kStrips * (horizonY - y)): under 0.01 below the top row, so the
// error is a small fraction of the row amplitude times that, well under one 8-bit unit.
constexpr int kStrips = 16;
core::ImageF idealOfPlane(const GratingAndRows& t, const RecedingPlane& p, int width,
                              int height, double slide);
// The same for several slides at once: u does not depend on the slide, so the grating's share is
// integrated once and only the row pattern's (one mean per row) per slide.
std::vector<core::ImageF> idealsOfPlane(const GratingAndRows& t, const RecedingPlane& p,
                                            int width, int height,
                                            const std::vector<double>& slides);

}  // namespace glassay::reference::aniso
