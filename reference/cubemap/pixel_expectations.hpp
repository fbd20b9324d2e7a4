#pragma once
// What every pixel of a drawing with per-vertex cube coordinates must sample: the (s t r) each
// pixel center interpolates from its triangle's vertices (equation 3.8 of glspec21 3.5.1: linear in
// window coordinates where every clip w is 1, perspective-correct otherwise), the face table 3.19
// selects for it and the faces and texels allowed within the precision bound.
#include <array>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "reference/cubemap/sample_bounds.hpp"

namespace glassay::reference::cubemap {

struct CubeVertex {
    glm::dvec2 window;  // window coordinates in pixels
    glm::dvec3 coord;   // (s t r): given, or generated per vertex by texgen
    double w = 1;       // clip w: attributes interpolate perspective-correctly (glspec21 3.5.1)
};

struct CubeTriangle {
    std::array<CubeVertex, 3> v;
    int level = 0;   // the mip level the drawing forces (BASE_LEVEL = MAX_LEVEL)
    int group = -1;  // a tile of the scene; tie tiles report their face per group
};

struct PixelExpect {
    bool covered = false;
    bool mayBeEmpty = false;  // within the snapping bound of an outer edge: coverage may differ
    bool tie = false;         // more than one face is allowed
    int tableFace = -1;       // the face table 3.19 selects for the reference direction
    int level = 0;
    int size = 1;  // texels on a side of that level
    int group = -1;
    glm::dvec3 direction{0};
    glm::dvec3 eps{0};  // how far the GL's direction may be from `direction`, per component
    AllowedSamples allowed;
};

struct PixelExpectations {
    int width = 0, height = 0;
    std::vector<PixelExpect> pixels;  // row 0 at the bottom
    const PixelExpect& at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
};

// baseSize: texels on a side of level 0 (level L has max(1, floor(baseSize / 2^L)); glspec21
// 3.8.8).
PixelExpectations expectPixels(int width, int height, std::span<const CubeTriangle> triangles,
                               int baseSize, const SamplePrecision& precision);

}  // namespace glassay::reference::cubemap
