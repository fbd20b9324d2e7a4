#pragma once
// The coordinate-encoding texels of the cube cases: every texel's color names its own face, mip
// level and (i, j) index, so that a NEAREST-sampled fragment says exactly which texel the GL used.
// Header only: analysis/ decodes with the same constants without linking reference/.
#include <array>
#include <cstdint>
#include <optional>

namespace glassay::reference::cubemap {

// Each field is stored as kStep * value + kStep / 2. A decoded value is the nearest code; any
// value within kTolerance of a code decodes to it. kStep = 4 leaves one unit either way, which
// is what a readback off by one unit in the last place (harmless-readback-ulp) can move, and
// RGBA8 through REPLACE into an RGBA8 framebuffer is otherwise exact (glspec21 2.14.9, 4.3.2).
inline constexpr int kStep = 4;
inline constexpr int kTolerance = 1;
inline constexpr int kMaxIndex = 256 / kStep - 1;  // 63: faces up to 64 texels on a side
inline constexpr int kLevelsPerFace = 8;           // blue holds face * 8 + level
inline constexpr std::uint8_t kCodedAlpha = 255;   // alpha marks a texel, 0 the background

struct TexelId {
    int face = -1, level = 0, i = 0, j = 0;
    bool operator==(const TexelId&) const = default;
};

inline std::uint8_t encodeField(int value) {
    return static_cast<std::uint8_t>(kStep * value + kStep / 2);
}

// The value v encodes, or -1 when it lies outside every code's tolerance.
inline int decodeField(int v) {
    const int value = v / kStep;  // the code nearest v
    const int off = v - (kStep * value + kStep / 2);
    return off >= -kTolerance && off <= kTolerance ? value : -1;
}

inline std::array<std::uint8_t, 4> encodeTexel(const TexelId& t) {
    return {encodeField(t.i), encodeField(t.j), encodeField(t.face * kLevelsPerFace + t.level),
            kCodedAlpha};
}

enum class Decoded { Texel, Background, Invalid };

struct DecodedTexel {
    Decoded kind = Decoded::Invalid;
    TexelId id;
};

// Alpha at or above one half is a texel (the background is cleared to 0).
inline DecodedTexel decodeTexel(const std::uint8_t* rgba) {
    if (rgba[3] < 128) return {Decoded::Background, {}};
    const int i = decodeField(rgba[0]), j = decodeField(rgba[1]), fl = decodeField(rgba[2]);
    if (i < 0 || j < 0 || fl < 0 || fl / kLevelsPerFace >= 6 || rgba[3] < 255 - kTolerance)
        return {Decoded::Invalid, {}};
    return {Decoded::Texel, {fl / kLevelsPerFace, fl % kLevelsPerFace, i, j}};
}

}  // namespace glassay::reference::cubemap
