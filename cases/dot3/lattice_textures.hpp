#pragma once
// Texture contents that sweep combiner inputs: every texel a different value, so one draw checks
// thousands of input combinations.
#include "core/image.hpp"

namespace glassay::cases::dot3 {

inline constexpr int kLatticeSize = 64;

// Signed-vector texels for DOT3: components 128 +- a random offset whose amplitude grows along
// rows (alongRows) or columns, so the dot products of two such textures range from near zero
// (where RGB_SCALE 4 still stays below 1) to the extremes; alpha random. `salt` separates textures.
core::Image8 vectorLattice(int salt, bool alongRows);

// Uniformly random bytes in all four channels, with the extremes 0 and 255 in the first row.
core::Image8 byteLattice(int salt);

}  // namespace glassay::cases::dot3
