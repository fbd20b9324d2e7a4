#pragma once
// Which faces and texels a conforming GL may sample for a direction known only to within a
// bound: the per-pixel allowed set the cube cases check against.
#include <array>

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

// Texel indices (i along s, j along t) the GL may use on one face, both ends included.
struct TexelRange {
    int face = -1;
    int iMin = 0, iMax = 0, jMin = 0, jMax = 0;
    bool contains(int f, int i, int j) const {
        return f == face && i >= iMin && i <= iMax && j >= jMin && j <= jMax;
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
};

// The faces a direction within `eps` (per component) of `r` may select, each with the range of
// its (s t) = ((sc/|ma| + 1)/2, (tc/|ma| + 1)/2) over that neighbourhood, before any wrap mode.
struct FaceSTRange {
    int face = -1;
    double sLo = 0, sHi = 0, tLo = 0, tHi = 0;
};
struct FaceSTRanges {
    int count = 0;
    std::array<FaceSTRange, 6> faces{};
};
FaceSTRanges faceSTRanges(const glm::dvec3& r, const glm::dvec3& eps, double relative);

// Every face and NEAREST texel (CLAMP_TO_EDGE, glspec21 3.8.7 and 3.8.8) of a face `size`
// texels wide that a direction within `eps` (per component) of `r` can select.
AllowedSamples allowedSamples(const glm::dvec3& r, const glm::dvec3& eps, int size,
                              double relative);

}  // namespace glassay::reference::cubemap
