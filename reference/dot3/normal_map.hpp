#pragma once
// The content-pipeline tool of DOT3 bump mapping: a height map becomes a tangent-space normal map,
// each unit normal encoded from [-1, 1] to bytes as the combiner's DOT3 expects (2b/255 - 1 is
// the signed value ARB_texture_env_dot3's (Arg - 0.5) * 2 recovers).
#include <cstdint>

#include <glm/vec3.hpp>

#include "core/image.hpp"

namespace glassay::reference::dot3 {

// [-1, 1] -> 0..255, rounding to nearest.
std::uint8_t encodeSigned(double v);
// 0..255 -> [-1, 1].
double decodeSigned(int b);
glm::dvec3 decodeVector(int r, int g, int b);

// Heights (one channel, 0..255 meaning 0..1) to normals (RGBA, alpha 255): central differences
// with the edges clamped, the normal (-dh/dx * bumpiness, -dh/dy * bumpiness, 1) normalized.
core::Image8 normalMapFromHeights(const core::Image8& heights, double bumpiness);

// A height map for the cases: a few round bumps and a ridge, so every slope direction occurs.
core::Image8 bumpyHeights(int width, int height);

// A base texture: a checker of two colors, so stage 1's MODULATE shows against both.
core::Image8 checkerBase(int width, int height, int cells);

}  // namespace glassay::reference::dot3
