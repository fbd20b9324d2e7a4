#pragma once
// Which environments the three combiner-lattice draws test, and the pairs they cover together
// (lattice_plan.cpp); lattice.cpp draws and judges them.
#include <memory>
#include <vector>

#include "cases/dot3/combine_gl.hpp"
#include "harness/case.hpp"
#include "reference/dot3/coverage.hpp"

namespace glassay::cases::dot3 {

// The three lattice draws: unit 1 with the sources TEXTURE, CONSTANT, PRIMARY_COLOR, PREVIOUS;
// unit 1 with crossbar sources beside them; unit 0, where PREVIOUS is the primary color.
enum class LatticeDraw { Combine, Crossbar, Unit0 };

// The texture unit whose environments the draw tests.
int testedUnit(LatticeDraw d);

// The environments the draw tests, computed once per worker (the reference memo).
std::shared_ptr<const std::vector<ref::PlacedStage>> placedOnce(CaseContext& ctx, LatticeDraw d);

// Which pairs of function, operand, source and scale this draw and the three lattice draws
// together exercise; `missingPairs` gets how many of all pairs none of them covers.
reports::Table coverageTable(CaseContext& ctx, LatticeDraw self, int& missingPairs);

}  // namespace glassay::cases::dot3
