#pragma once
// The two-stage DOT3 bump mapping as the pipeline cases draw it: its textures and its render
// pass, shared by the window-space and the perspective quads.
#include <functional>
#include <vector>

#include "cases/dot3/combine_gl.hpp"
#include "harness/case.hpp"

namespace glassay::cases::dot3 {

// The normal map made by the content tool from the bumpy height map (0.3 height units per
// texture width) and the checkered base texture, both 64 x 64.
struct BumpTextures {
    core::Image8 normals, base;
};
BumpTextures bumpTextures();

// In the render phase: `project` sets the matrices, then the normal map is bound on unit 0 and
// the base on unit 1 with `stages` (one per unit) applied, and `draw` sends the geometry.
// Returns the color buffer read back.
core::Image8 renderBumpMapping(CaseContext& ctx, const BumpTextures& textures,
                               const std::vector<ref::Stage>& stages,
                               const std::function<void()>& project,
                               const std::function<void()>& draw);

}  // namespace glassay::cases::dot3
