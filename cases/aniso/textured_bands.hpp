#pragma once
// What the aniso cases draw: horizontal bands across the framebuffer, each an orthographic view
// of a textured plane at its own tilt and turn (an affine plane-to-texture mapping), so the
// level of detail of every pixel is known exactly. Shared by the rule, baseline and quality
// cases.
#include <initializer_list>
#include <string>
#include <vector>

#include "analysis/aniso/band_quality.hpp"
#include "core/image.hpp"
#include "harness/gl/api.hpp"
#include "harness/gl/objects.hpp"
#include "reference/aniso/lod.hpp"
#include "reference/aniso/mip_chain.hpp"
#include "reference/aniso/texture_filter.hpp"

namespace glassay::cases::aniso {

namespace ref = reference::aniso;

// One plane: Px = scaleX, Py = scaleY base-level texels per pixel, turned by angleDeg.
struct Footprint {
    double scaleX, scaleY, angleDeg;
};

struct Band {
    Footprint footprint;
    ref::AffineMap map;  // window (x, y) to base-level texels
    int y0 = 0, y1 = 0;  // rows [y0, y1)
};

// Splits the framebuffer's rows evenly among the footprints. The map puts texture coordinate
// near zero at each band's centre: small coordinates keep the float error of interpolation small.
std::vector<Band> layoutBands(const std::vector<Footprint>& footprints, int width, int height);

// The band holding row y, or null in the margin of two rows along each band's top and bottom
// (rows whose 2x2 quad may reach into the neighbouring band are not judged).
const Band* judgedBand(const std::vector<Band>& bands, int y);

// The rows judgedBand judges: of one band, and of each band in turn.
analysis::aniso::RowSpan judgedRows(const Band& b);
std::vector<analysis::aniso::RowSpan> judgedRows(const std::vector<Band>& bands);

// Uploads every level of the chain to a new TEXTURE_2D, REPEAT in s and t: as RGBA8 on desktop,
// as RGBA on ES 1.1, where internalformat must match format (es_full_spec_1.1 3.7.1) and the
// store is 8 bits per component on the drivers glassay runs.
gl::Texture uploadMipChain(const gl::Api& gl, const ref::MipChain& chain);

// uploadMipChain, filtered by `filter` in minification and glMagFilter(filter) in magnification.
gl::Texture uploadFilteredMipChain(const gl::Api& gl, const ref::MipChain& chain,
                                   ref::MinFilter filter);

// Window coordinates in pixels through an orthographic projection (identity modelview), and
// TEXTURE_2D enabled under REPLACE, so a fragment's color is its filtered texel unchanged.
void setUpWindowTexturing(const gl::Api& gl, int width, int height);

// Window-space quads, corners in the order (x0,y0) (x1,y0) (x1,y1) (x0,y1), with `stSize`
// texture coordinates a corner (2 for (s,t), 4 for (s,t,0,q)). Desktop draws them as it always
// has, between Begin(QUADS) and End; ES 1.1 has neither (es_full_spec_1.1 2.6, 2.8), so there
// they are two triangles each from vertex arrays.
struct WindowQuads {
    int stSize = 2;
    std::vector<float> xy;  // 2 a corner
    std::vector<float> st;  // stSize a corner
    void corner(float x, float y, std::initializer_list<float> texCoord);
};
void drawWindowQuads(const gl::Api& gl, const WindowQuads& quads);

// Draws the bands with the bound TEXTURE_2D under REPLACE, an orthographic projection onto
// window coordinates and texture coordinates s = u / baseWidth, t = v / baseHeight.
void drawBands(const gl::Api& gl, const std::vector<Band>& bands, int width, int height,
               int baseWidth, int baseHeight);

GLenum glMinFilter(ref::MinFilter f);
GLenum glMagFilter(ref::MinFilter f);  // NEAREST for NEAREST, LINEAR otherwise

// The coordinate error the spec allows at texel coordinate (u, v): one part in 10^5 of the
// magnitudes that enter the interpolation (glspec21 2.1.1).
double coordinateError(double u, double v, int baseWidth);

}  // namespace glassay::cases::aniso
