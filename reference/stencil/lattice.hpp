#pragma once
// The lattice the stencil-semantics cases draw over. The framebuffer is cut into tiles of
// 32 x 16 pixels; each tile gets one draw with its own stencil state. Inside a tile every
// starting stencil value 0..255 occurs twice: once in the left 16 x 16 half, where the stored
// depth is 0 so the drawn fragment (window depth 0.5, DepthFunc LESS) fails the depth test, and
// once in the right half, where the stored depth is 1 and it passes. So one draw shows what its
// state does on every value along the sfail, dpfail and dppass paths.
#include <cstdint>
#include <span>
#include <vector>

#include "core/image.hpp"
#include "reference/stencil/stencil_ops.hpp"
#include "reference/stencil_write.hpp"

namespace glassay::reference::stencil {

inline constexpr int kTileWidth = 32, kTileHeight = 16;

struct Lattice {
    int width = 0, height = 0;

    int tilesX() const { return width / kTileWidth; }
    int tilesY() const { return height / kTileHeight; }
    int tileCount() const { return tilesX() * tilesY(); }
    // Tile i, row-major from the bottom left.
    core::Rect tile(int i) const {
        return {(i % tilesX()) * kTileWidth, (i / tilesX()) * kTileHeight, kTileWidth, kTileHeight};
    }

    static std::uint8_t start(int x, int y) {
        return static_cast<std::uint8_t>(x % 16 + 16 * (y % 16));
    }
    static bool depthPasses(int x, int /*y*/) { return x % kTileWidth >= 16; }

    // Starting stencil values for every pixel (one channel), and the stored depths (0 or 1).
    core::Image8 startImage() const;
    std::vector<float> depthImage() const;
};

// What one round of draws must leave: tile i drawn with perTile[i] (the state the spec says its
// fragments use, after facing is resolved); pixels outside those tiles keep their start value.
struct LatticeExpectation {
    core::Image8 stencil;  // one channel
    core::Image8 written;  // one channel: 1 where the fragment passes and writes colour
    core::Image8 slot;     // one channel: the Slot taken, 255 where nothing was drawn
};

LatticeExpectation expectLattice(const Lattice& l, std::span<const FaceState> perTile,
                                 ReplaceRef replace = ReplaceRef::Clamped);

}  // namespace glassay::reference::stencil
