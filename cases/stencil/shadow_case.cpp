#include "cases/stencil/shadow_case.hpp"

#include <fmt/format.h>

#include "analysis/compare.hpp"
#include "analysis/stencil/stencil_compare.hpp"
#include "cases/stencil/volume_draw.hpp"

namespace glassay::cases::stencil {

namespace rs = reference::stencil;

namespace {

struct LightResult {
    analysis::stencil::MaskedDiff diff;
    rs::ExpectedStencil expected;
    core::Image8 actual;
};

}  // namespace

Verdict runShadowCase(CaseContext& ctx, const ShadowCase& c) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    GLint subpixelBits = 4;
    gl.GetIntegerv(GL_SUBPIXEL_BITS, &subpixelBits);
    rs::RasterSettings scene{w, h, rs::edgeMarginFor(subpixelBits), c.depthClamp, true};
    rs::RasterSettings volumes = scene;
    volumes.frontFaceCcw = !c.volumesClockwise;

    std::string failures;
    std::size_t mismatches = 0, compared = 0, edge = 0, depth = 0;
    for (std::size_t li = 0; li < c.scenes.size(); ++li) {
        rs::ShadowScene geometry;
        rs::ClipTriangles drawn;
        {
            auto t = ctx.phase(Phase::Setup);
            geometry = rs::buildShadowScene(c.scenes[li], c.volumes, w, h);
            drawn = geometry.volumes;
            if (c.order != ShadowCase::Order::AsBuilt)
                drawn = rs::byFacing(drawn, w, h, c.order == ShadowCase::Order::EyeFacingFirst);
            if (c.volumesClockwise) drawn = rs::reversedWinding(drawn);
        }
        {
            auto t = ctx.phase(Phase::Render);
            gl.ClearStencil(0);
            gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
            if (c.depthClamp) gl.Enable(GL_DEPTH_CLAMP);
            drawScene(gl, geometry.scene);
            beginVolumes(gl);
            if (c.volumesClockwise) gl.FrontFace(GL_CW);
            c.draw(gl, drawn, c.layers);
            endVolumes(gl);
            gl.Disable(GL_DEPTH_CLAMP);
        }
        LightResult r;
        r.actual = ctx.readStencil();
        const core::Image8 sceneImage = ctx.readColor();
        {
            auto t = ctx.phase(Phase::Reference);
            r.expected = rs::expectedStencil(geometry.scene, scene, drawn, volumes, c.technique,
                                             c.layers, c.writeMask);
        }
        {
            auto t = ctx.phase(Phase::Analysis);
            r.diff =
                analysis::stencil::compareMasked(r.actual, r.expected.stencil, r.expected.excluded);
        }
        const std::string suffix = li == 0 ? "" : fmt::format("_light{}", li);
        ctx.savePng("actual" + suffix, analysis::stencil::falseColor(r.actual));
        ctx.savePng("expected" + suffix,
                    analysis::stencil::falseColor(r.expected.stencil, &r.expected.excluded));
        ctx.savePng("error" + suffix, r.diff.errorMap);
        ctx.savePng("scene" + suffix, sceneImage);
        if (r.diff.mismatches)
            ctx.saveExr("difference" + suffix, analysis::difference(r.actual, r.expected.stencil));
        mismatches += r.diff.mismatches;
        compared += r.diff.compared;
        edge += r.expected.edgePixels;
        depth += r.expected.depthPixels;
        if (r.diff.mismatches && failures.empty())
            failures = fmt::format("light {} at ({}, {}, {}): {}", li, c.scenes[li].light.x,
                                   c.scenes[li].light.y, c.scenes[li].light.z,
                                   analysis::stencil::describe(r.diff));
    }
    Verdict v = mismatches == 0
                    ? Verdict::pass(fmt::format(
                          "stencil matches the reference at all {} compared pixels of {} light "
                          "positions; {} excluded at edges (margin {:.4f} px, SUBPIXEL_BITS {}), "
                          "{} at depth ties",
                          compared, c.scenes.size(), edge, scene.edgeMargin, subpixelBits, depth))
                    : Verdict::fail(fmt::format("{} stencil values wrong; {}: {}; {}", mismatches,
                                                failures, rs::ruleText(c.technique), c.source));
    v.metrics["mismatched_pixels"] = static_cast<double>(mismatches);
    v.metrics["compared_pixels"] = static_cast<double>(compared);
    v.metrics["edge_excluded_pixels"] = static_cast<double>(edge);
    v.metrics["depth_excluded_pixels"] = static_cast<double>(depth);
    v.metrics["edge_margin_px"] = scene.edgeMargin;
    return v;
}

}  // namespace glassay::cases::stencil
