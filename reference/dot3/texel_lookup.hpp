#pragma once
// What a NEAREST, CLAMP_TO_EDGE texture gives a pixel when its coordinates run from 0 to 1
// across a window rectangle (glspec21 3.8.8): the texture source color of table 3.20.
#include <vector>

#include "core/image.hpp"
#include "reference/dot3/interval.hpp"
#include "reference/dot3/raster.hpp"

namespace glassay::reference::dot3 {

// The window rectangle a texture spans: texture coordinates go from 0 to 1 across it.
struct WindowSpan {
    int x0, y0, w, h;
};

// The texture source color (RGBA) of the texels NEAREST may pick at the center of pixel (x, y):
// the texel's bytes exactly, or the hull of the two (or four) texels possible within
// kTexelTolerance of a texel boundary.
ColorInterval texelAt(const core::Image8& tex, int x, int y, WindowSpan span);

// texelAt for the pixels of a width x height window, with the texel range of every column and
// row worked out once: a case asks for two textures at every pixel, and the per-axis division and
// rounding were most of the cost. The answers are texelAt's to the bit. Keeps a reference to
// `tex`.
class NearestTexels {
  public:
    NearestTexels(const core::Image8& tex, WindowSpan span, int width, int height);
    // Pixels outside the window go through texelAt.
    ColorInterval at(int x, int y) const;

  private:
    const core::Image8& tex_;
    WindowSpan span_;
    std::vector<TexelRange> columns_, rows_;
};

}  // namespace glassay::reference::dot3
