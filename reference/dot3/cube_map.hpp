#pragma once
// The normalization cube map, the classic remedy for interpolated light vectors that shorten: a
// cube map whose texel in every direction holds that direction, normalized and encoded like a
// normal map. Looked up with the interpolated (unnormalized) vector as (s, t, r), it returns the
// unit vector (to texel precision). Face selection and face coordinates follow glspec21 3.8.6 and
// table 3.19; NEAREST with CLAMP_TO_EDGE (3.8.7, 3.8.8).
#include <array>

#include <glm/vec3.hpp>

#include "core/image.hpp"
#include "reference/dot3/interval.hpp"

namespace glassay::reference::dot3 {

// Faces in the order of the GL's targets: +X, -X, +Y, -Y, +Z, -Z.
struct CubeMap {
    int size = 0;
    std::array<core::Image8, 6> faces;
};

// The direction through face coordinates (s, t) in [0, 1] of `face` (table 3.19 inverted).
glm::dvec3 cubeDirection(int face, double s, double t);

// Every texel holds the normalized direction through its center, encoded (encodeSigned), alpha 255.
CubeMap normalizationCubeMap(int size);

// The texture source color NEAREST may return for any direction in the box `r` (an interpolated
// (s, t, r) with its bound): the hull of every texel of every face that may be selected. Where
// two magnitudes may tie the GL's tie rule is its own (3.8.6), so both faces are candidates.
// The box must not contain the zero vector.
ColorInterval cubeNearest(const CubeMap& map, const std::array<Interval, 3>& r);

}  // namespace glassay::reference::dot3
