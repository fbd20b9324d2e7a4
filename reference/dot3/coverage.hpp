#pragma once
// Which pairs of combiner parameters a set of draws exercises together: the lattice's promise
// that every function, operand, source and scale meets every other at least once (issue 4).
// Sources are told apart by what they read: PREVIOUS on unit 0 is the primary color (3.8.13),
// PREVIOUS above unit 0 the previous environment, TEXTUREn the crossbar's texture of unit n.
#include <string>
#include <vector>

#include "reference/dot3/combiner.hpp"

namespace glassay::reference::dot3 {

// A stage as one draw used it.
struct PlacedStage {
    Stage stage;
    int unit = 0;
};

// One kind of pair, e.g. "RGB function x source", with the pairs a set of draws covers.
struct PairCoverage {
    std::string kind;
    int total = 0;
    int covered = 0;
    std::vector<std::string> missing;  // "SUBTRACT with PREVIOUS (unit 0)"
};

// Every kind of pair of the RGB side (function, operand, source, RGB_SCALE) and of the alpha side
// (COMBINE_ALPHA function, alpha operand, source, ALPHA_SCALE; not for DOT3_RGBA stages, which
// ignore COMBINE_ALPHA), over the arguments each function reads.
std::vector<PairCoverage> pairwiseCoverage(const std::vector<PlacedStage>& draws);

}  // namespace glassay::reference::dot3
