#pragma once
// The ideal image of a textured plane: for each pixel, the texture integrated over the pixel's
// footprint through the exact plane-to-texture mapping. The texture is the continuous function
// that bilinear reconstruction of level 0 defines (glspec21 eq. 3.26, REPEAT); the pixel filter
// is a box over the pixel's square, integrated by stratified supersampling dense enough that
// samples lie at most a quarter texel apart along both footprint axes (at least 8 x 8).
// This is ground truth to score filters against, not a conformance expectation.
#include <cstdint>
#include <vector>

#include "core/image.hpp"
#include "reference/aniso/lod.hpp"
#include "reference/aniso/mip_chain.hpp"

namespace glassay::reference::aniso {

struct IdealBand {
    AffineMap map;       // window to level-0 texels
    int y0 = 0, y1 = 0;  // rows [y0, y1)
};

// The definition: every pixel of every band the mean of its nx x ny bilinear samples of level 0
// (at least 8 along each axis, a quarter texel apart), summed row of samples by row of samples,
// in each of the four channels. RGBA as floats in texel units (0..255); rows outside every band
// stay 0. Plain and slow: what idealImage must reproduce bit for bit.
core::ImageF idealImageByDefinition(const MipLevel& level0, const std::vector<IdealBand>& bands,
                                    int width, int height);

// idealImageByDefinition, computed faster: bands whose footprint is axis-aligned are integrated
// separably (weights per column and per row), a grey texture on one channel, and a pixel whose
// faster sum could round to another float is computed by the definition.
core::ImageF idealImage(const MipLevel& level0, const std::vector<IdealBand>& bands, int width,
                        int height);

}  // namespace glassay::reference::aniso
