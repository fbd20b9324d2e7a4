#include "cases/stencil/shadow_case.hpp"

#include <fmt/format.h>

#include "analysis/compare.hpp"
#include "analysis/stencil/stencil_compare.hpp"
#include "cases/stencil/citations.hpp"
#include "cases/stencil/volume_draw.hpp"
#include "reference/stencil/scenes.hpp"

namespace glassay::cases::stencil {

namespace rs = reference::stencil;

namespace {

std::vector<rs::SceneSpec> scenesOf(const ShadowCase& c) {
    return c.scenes == Scenes::EyeInside ? rs::eyeInsideScenes(c.farAtInfinity)
                                         : rs::groundSphereBoxScenes(c.farAtInfinity);
}

// How the reference rasterizes the scene and the volumes.
struct Raster {
    GLint subpixelBits = 4;
    rs::RasterSettings scene, volumes;
};
Raster rasterFor(CaseContext& ctx, const ShadowCase& c) {
    Raster r;
    ctx.gl.GetIntegerv(GL_SUBPIXEL_BITS, &r.subpixelBits);
    r.scene = {ctx.width(), ctx.height(), rs::edgeMarginFor(r.subpixelBits), c.depthClamp, true};
    r.volumes = r.scene;
    r.volumes.frontFaceCcw = !c.volumesClockwise;
    return r;
}

// The scene of one light and its volumes in the order and winding the case submits them.
struct LightGeometry {
    rs::ShadowScene geometry;
    rs::ClipTriangles drawn;
};
LightGeometry buildLight(CaseContext& ctx, const ShadowCase& c, const rs::SceneSpec& spec) {
    const int w = ctx.width(), h = ctx.height();
    auto t = ctx.phase(Phase::Setup);
    LightGeometry l;
    l.geometry = rs::buildShadowScene(spec, c.volumes, w, h);
    l.drawn = l.geometry.volumes;
    if (c.order != ShadowCase::Order::AsBuilt)
        l.drawn = rs::byFacing(l.drawn, w, h, c.order == ShadowCase::Order::EyeFacingFirst);
    if (c.volumesClockwise) l.drawn = rs::reversedWinding(l.drawn);
    return l;
}

void renderLight(CaseContext& ctx, const Painter& p, const ShadowCase& c, const LightGeometry& l) {
    const auto& gl = ctx.gl;
    auto t = ctx.phase(Phase::Render);
    gl.ClearStencil(0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    if (c.depthClamp) gl.Enable(GL_DEPTH_CLAMP);
    drawScene(p, l.geometry.scene);
    beginVolumes(gl);
    if (c.volumesClockwise) gl.FrontFace(GL_CW);
    if (c.writeMask != 0xFF) gl.StencilMask(c.writeMask);
    drawPasses(p, c.passes, l.drawn, c.layers);
    endVolumes(gl);
    // ES 1.1 has no DEPTH_CLAMP (naming it is INVALID_ENUM); no ES 1.1 row enables it. ES 3 has
    // it only with EXT_depth_clamp, which the rows that enable it require.
    if (!ctx.es() || c.depthClamp) gl.Disable(GL_DEPTH_CLAMP);
}

struct LightResult {
    analysis::stencil::MaskedDiff diff;
    rs::ExpectedStencil expected;
};

// Reads the light's stencil and colour back, compares the stencil with the reference and saves
// the images under `suffix`.
LightResult judgeLight(CaseContext& ctx, const ShadowCase& c, const Raster& raster,
                       const LightGeometry& l, const std::string& suffix) {
    // Colour first: on ES 1.1 reading the stencil draws over the colour buffer.
    const core::Image8 sceneImage = ctx.readColor();
    const core::Image8 actual = ctx.readStencil();
    LightResult r;
    {
        auto t = ctx.phase(Phase::Reference);
        r.expected = rs::expectedStencil(l.geometry.scene, raster.scene, l.drawn, raster.volumes,
                                         c.technique, c.layers, c.writeMask);
    }
    {
        auto t = ctx.phase(Phase::Analysis);
        r.diff = analysis::stencil::compareMasked(actual, r.expected.stencil, r.expected.excluded);
    }
    ctx.savePng("actual" + suffix, analysis::stencil::falseColor(actual));
    ctx.savePng("expected" + suffix,
                analysis::stencil::falseColor(r.expected.stencil, &r.expected.excluded),
                "expected: the reference stencil in false colour, matched exactly; a grey "
                "checker where excluded");
    ctx.savePng("error" + suffix, r.diff.errorMap);
    ctx.savePng("scene" + suffix, sceneImage);
    if (r.diff.mismatches)
        ctx.saveExr("difference" + suffix, analysis::difference(actual, r.expected.stencil));
    return r;
}

// The counts over all lights, written into the verdict at once.
struct ShadowMetrics {
    std::size_t mismatches = 0, compared = 0, edge = 0, depth = 0;
    double edgeMargin = 0;
    std::string firstFailure;  // the first light with wrong values, and where

    void add(const LightResult& r, std::size_t light, const rs::SceneSpec& spec) {
        mismatches += r.diff.mismatches;
        compared += r.diff.compared;
        edge += r.expected.edgePixels;
        depth += r.expected.depthPixels;
        if (r.diff.mismatches && firstFailure.empty())
            firstFailure =
                fmt::format("light {} at ({}, {}, {}): {}", light, spec.light.x, spec.light.y,
                            spec.light.z, analysis::stencil::describe(r.diff));
    }
    void writeTo(Verdict& v) const {
        v.metrics["mismatched_pixels"] = static_cast<double>(mismatches);
        v.metrics["compared_pixels"] = static_cast<double>(compared);
        v.metrics["edge_excluded_pixels"] = static_cast<double>(edge);
        v.metrics["depth_excluded_pixels"] = static_cast<double>(depth);
        v.metrics["edge_margin_px"] = edgeMargin;
    }
};

}  // namespace

Verdict runShadowCase(CaseContext& ctx, const ShadowCase& c) {
    const Painter painter(ctx);
    if (auto failed = painter.failure(ctx)) return *failed;
    const Raster raster = rasterFor(ctx, c);
    const std::vector<rs::SceneSpec> scenes = scenesOf(c);
    ShadowMetrics m;
    m.edgeMargin = raster.scene.edgeMargin;
    for (std::size_t li = 0; li < scenes.size(); ++li) {
        const LightGeometry l = buildLight(ctx, c, scenes[li]);
        renderLight(ctx, painter, c, l);
        const std::string suffix = li == 0 ? "" : fmt::format("_light{}", li);
        m.add(judgeLight(ctx, c, raster, l, suffix), li, scenes[li]);
    }
    Verdict v =
        m.mismatches == 0
            ? Verdict::pass(fmt::format(
                  "stencil matches the reference at all {} compared pixels of {} light "
                  "positions; {} excluded at edges (margin {:.4f} px, SUBPIXEL_BITS {}), "
                  "{} at depth ties",
                  m.compared, scenes.size(), m.edge, m.edgeMargin, raster.subpixelBits, m.depth))
            : Verdict::fail(fmt::format(
                  "{} stencil values wrong; {}: {}; {}", m.mismatches, m.firstFailure,
                  citedOn(ctx.api(), rs::ruleText(c.technique)),
                  shaderOnly(ctx.api()) ? citedOn(ctx.api(), c.source) : std::string(c.source)));
    m.writeTo(v);
    return v;
}

}  // namespace glassay::cases::stencil
