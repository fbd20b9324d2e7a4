#pragma once
// Which faces and texels a conforming GL may sample for a direction known only to within a
// bound: the per-pixel allowed set the cube cases check against.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace glassay::reference::cubemap {

// How exactly a GL computes a fragment's (s t r) and the face coordinates from it.
struct SamplePrecision {
    // Vertices may be snapped to 2^-SUBPIXEL_BITS of a pixel (glspec21 3.5.1, table 6.35), which
    // moves each interpolated attribute by up to its screen gradient times that much.
    double positionQuantum = 1.0 / 16;
    // "accurate to about 1 part in 10^5" (glspec21 2.1.1), for interpolation and for the
    // division sc/|ma|.
    double relative = 1e-5;
};

// Texel indices (i along s, j along t) the GL may use on one face, both ends included. 16 bits
// (faces up to 32767 texels wide): the pixel expectations keep one or more per pixel.
struct TexelRange {
    std::int16_t face = -1;
    std::int16_t iMin = 0, iMax = 0, jMin = 0, jMax = 0;
    bool contains(int f, int i, int j) const {
        return f == face && i >= iMin && i <= iMax && j >= jMin && j <= jMax;
    }
};

// The faces and texels allowed at one pixel, in face order.
struct AllowedView {
    std::span<const TexelRange> faces;
    int count() const { return static_cast<int>(faces.size()); }
    bool contains(int f, int i, int j) const {
        for (const TexelRange& r : faces)
            if (r.contains(f, i, j)) return true;
        return false;
    }
    bool allowsFace(int f) const {
        for (const TexelRange& r : faces)
            if (r.face == f) return true;
        return false;
    }
};

struct AllowedSamples {
    int count = 0;  // faces whose major axis lies inside the bound: 1, or more at a tie
    std::array<TexelRange, 6> faces{};
    // Inline: analysis/ checks with these and links no reference/ code.
    bool contains(int f, int i, int j) const {
        for (int k = 0; k < count; ++k)
            if (faces[k].contains(f, i, j)) return true;
        return false;
    }
    bool allowsFace(int f) const {
        for (int k = 0; k < count; ++k)
            if (faces[k].face == f) return true;
        return false;
    }
    AllowedView view() const { return {std::span(faces.data(), size_t(count))}; }
};

// The faces a direction within `eps` (per component) of `r` may select, each with the range of
// its (s t) = ((sc/|ma| + 1)/2, (tc/|ma| + 1)/2) over that neighbourhood, before any wrap mode.
// Left uninitialized beyond `count`: this is made for every pixel, and zeroing six entries
// costs more than filling the one or two in use.
struct FaceSTRange {
    int face;
    double sLo, sHi, tLo, tHi;
};
struct FaceSTRanges {
    int count = 0;
    std::array<FaceSTRange, 6> faces;
};
FaceSTRanges faceSTRanges(const glm::dvec3& r, const glm::dvec3& eps, double relative);

// Every face and NEAREST texel (CLAMP_TO_EDGE, glspec21 3.8.7 and 3.8.8) of a face `size`
// texels wide that a direction within `eps` (per component) of `r` can select.
AllowedSamples allowedSamples(const glm::dvec3& r, const glm::dvec3& eps, int size,
                              double relative);
// The same, appended to `out`; returns how many faces.
int appendAllowedSamples(const glm::dvec3& r, const glm::dvec3& eps, int size, double relative,
                         std::vector<TexelRange>& out);

}  // namespace glassay::reference::cubemap
