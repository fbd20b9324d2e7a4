#pragma once
// The texture-environment chain on plain numbers, written from glspec21 3.8.13 (tables 3.23-3.25)
// and the DOT3 extensions as they read, independently of ChainPlan (combiner.hpp): the plain
// definition that ChainPlan computes faster and on intervals. The unit tests hold ChainPlan to
// it on random inputs; no case evaluates it.
#include <array>
#include <vector>

#include "reference/dot3/combiner.hpp"

namespace glassay::reference::dot3 {

using Rgba = std::array<double, 4>;

// One point of a fragment's inputs: every unit's filtered texture color, the primary color and,
// per stage, its TEXTURE_ENV_COLOR.
struct PointFragment {
    std::array<Rgba, kMaxUnits> textures{};
    Rgba primary{};
    std::vector<Rgba> constants;  // one per stage
};

// The chain's result for `f`, each stage's result clamped to [0, 1] and nothing rounded.
Rgba chainBySpec(const std::vector<Stage>& stages, const PointFragment& f, const Freedom& freedom);

}  // namespace glassay::reference::dot3
