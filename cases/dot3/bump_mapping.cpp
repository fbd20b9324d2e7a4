#include "cases/dot3/bump_mapping.hpp"

#include "reference/dot3/normal_map.hpp"

namespace glassay::cases::dot3 {

namespace {
constexpr int kTextureSize = 64;
constexpr double kBumpiness = 0.3;  // height units per texture width
}  // namespace

BumpTextures bumpTextures() {
    return {ref::normalMapFromHeights(ref::bumpyHeights(kTextureSize, kTextureSize), kBumpiness),
            ref::checkerBase(kTextureSize, kTextureSize, 4)};
}

core::Image8 renderBumpMapping(CaseContext& ctx, const BumpTextures& textures,
                               const std::vector<ref::Stage>& stages,
                               const std::function<void()>& project,
                               const std::function<void()>& draw) {
    const auto& gl = ctx.gl;
    auto t = ctx.phase(Phase::Render);
    project();
    gl::Texture t0 = bindTexture(gl, 0, textures.normals), t1 = bindTexture(gl, 1, textures.base);
    applyStage(gl, 0, stages[0]);
    applyStage(gl, 1, stages[1]);
    draw();
    return ctx.readColor();
}

}  // namespace glassay::cases::dot3
