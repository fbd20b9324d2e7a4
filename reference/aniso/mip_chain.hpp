#pragma once
// A mipmapped RGBA8 2D texture as the GL holds it: level i is max(1, w0 >> i) x max(1, h0 >> i)
// (glspec21 3.8.8, Mipmapping). Texels are addressed (i, j) from the bottom-left, as TexImage2D
// stores them.
#include <cstdint>
#include <vector>

namespace glassay::reference::aniso {

struct MipLevel {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // row j, column i at (j * width + i) * 4

    std::uint8_t texel(int i, int j, int c) const {
        return rgba[(static_cast<std::size_t>(j) * width + i) * 4 + c];
    }
};

struct MipChain {
    std::vector<MipLevel> levels;  // levels[0] is level 0
    int levelCount() const { return static_cast<int>(levels.size()); }
};

// Every level 0..log2(size) filled with independent pseudo-random RGB (alpha 255): no level is
// a filtered copy of another, so reading the wrong level, or blending the wrong pair, changes
// the result by tens of units instead of a fraction of one.
MipChain randomMipChain(int size, std::uint32_t seed);

// Every level a single colour: levels inside [allowedFirst, allowedLast] have blue 0, the others
// blue 255, so any weight a filter gives a forbidden level shows as blue. Red and green encode
// the level (for the picture).
MipChain levelColouredMipChain(int size, int allowedFirst, int allowedLast);

// Level 0 a sine grating of `cycles` periods across the texture, along u (varying with i);
// the other levels box-filtered from it, as a careful application builds its mipmap.
MipChain sineMipChain(int size, int cycles);

// Blue of a forbidden level in levelColouredMipChain; red of level l, and back.
constexpr std::uint8_t kForbiddenBlue = 255;
constexpr int redOfLevel(int l) {
    return 20 + 30 * l < 255 ? 20 + 30 * l : 255;
}
constexpr int levelOfRed(int r) {
    return (r - 20 + 15) / 30;
}

}  // namespace glassay::reference::aniso
