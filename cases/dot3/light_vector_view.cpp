#include "cases/dot3/light_vector_view.hpp"

namespace glassay::cases::dot3 {

ref::Stage replaceStage(ref::Source rgbSource) {
    ref::Stage s;
    s.rgb = s.alpha = ref::Function::Replace;
    s.rgbArgs[0] = {rgbSource, ref::Operand::SrcColor};
    s.alphaArgs[0] = {ref::Source::PrimaryColor, ref::Operand::SrcAlpha};
    return s;
}

core::Image8 LightVectorView::render(CaseContext& ctx, bool flat,
                                     const std::function<void()>& draw) const {
    const auto& gl = ctx.gl;
    // The texture environment applies only on a unit with texturing enabled, so unit 0 gets a
    // white texel the stage never reads.
    const core::Image8 white(1, 1, 4, 255);
    auto t = ctx.phase(Phase::Render);
    windowProjection(gl, ctx.width(), ctx.height());
    gl::Texture t0 = bindTexture(gl, 0, white);
    applyStage(gl, 0, stages_[0]);
    gl.ShadeModel(flat ? GL_FLAT : GL_SMOOTH);
    draw();
    gl.ShadeModel(GL_SMOOTH);
    return ctx.readColor();
}

namespace {
const ref::ColorInterval kWhiteTexel = ref::bytesColor(255, 255, 255, 255);  // not per pixel
}  // namespace

ref::PixelSetup LightVectorView::pixel(const ref::ColorInterval& primary) const {
    ref::PixelSetup p;
    p.stages = &stages_;
    p.fragment.primary = primary;
    // The white texel bound by render(), as the reference sees it.
    p.fragment.textures[0] = kWhiteTexel;
    return p;
}

}  // namespace glassay::cases::dot3
