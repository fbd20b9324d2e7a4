#pragma once
// The case bodies that the group files (pipeline.cpp, interpolation.cpp) register, by the helper
// file that defines them. A body draws, computes the reference's bounds and judges.
#include "harness/case.hpp"

namespace glassay::cases::dot3 {

// bump_quadrants.cpp: the tilted quad of reference/dot3/scene.hpp in the framebuffer's four
// quadrants, the light at a different position on its circle in each.
// The two-stage bump mapping, the quad as `cells` x `cells` cells.
Verdict bumpedQuadrants(CaseContext& ctx, int cells);
// The encoded light vectors alone, smooth or flat shaded.
Verdict lightVectorQuadrants(CaseContext& ctx, bool flat);

// perspective.cpp: a quad receding under Frustum.
// Primary color (left) and texture coordinates (right) interpolated perspective-correctly.
Verdict perspectiveInterpolation(CaseContext& ctx);
// The two-stage bump mapping on the receding quad.
Verdict perspectiveBumpMapping(CaseContext& ctx);

// normalization.cpp: bands of light vectors 0 to 170 degrees apart, interpolated as the primary
// color or renormalized by a normalization cube map.
Verdict vectorBands(CaseContext& ctx, bool cubeMap);

// primitives.cpp: the light vectors of the six polygon modes, smooth or flat shaded.
Verdict primitivePanels(CaseContext& ctx, bool flat);

}  // namespace glassay::cases::dot3
