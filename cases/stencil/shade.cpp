// stencil.shade.*: three ways to shade the shadow once the stencil holds the INVERT mask, checked
// per pixel against the reference composite (glspec21 4.1.5 stencil test, 4.1.8 blending).
#include <array>
#include <cmath>
#include <map>
#include <span>

#include <fmt/format.h>

#include "analysis/stencil/blend_compare.hpp"
#include "analysis/stencil/multipass_compare.hpp"
#include "analysis/stencil/stencil_compare.hpp"
#include "cases/common/portable.hpp"
#include "cases/stencil/citations.hpp"
#include "cases/stencil/requirements.hpp"
#include "cases/stencil/volume_draw.hpp"
#include "harness/registry.hpp"
#include "reference/stencil/scenes.hpp"
#include "reference/stencil/techniques.hpp"

namespace glassay::cases::stencil {

namespace {

namespace rs = reference::stencil;
using reference::stencil::ClipTriangles;

enum class Method {
    Overlay,      // a full-screen quad blended where the stencil is set
    Multipass,    // ambient everywhere, the direct light added where the stencil is clear
    VolumeAgain,  // the volume drawn again into colour, blended once per pixel where it is set
};

void stencilInvertMask(const Painter& p, const ClipTriangles& volumes) {
    const gl::Api& gl = p.gl;
    beginVolumes(gl);
    gl.Enable(GL_CULL_FACE);
    gl.StencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    gl.CullFace(GL_FRONT);
    drawTriangles(p, volumes, false);
    gl.CullFace(GL_BACK);
    drawTriangles(p, volumes, false);
    endVolumes(gl);
}

// One triangle over the viewport: immediate mode on desktop, a vertex array on ES 1.1, which has
// no Begin/End (es_full_spec_1.1 2.6), the GLSL program on the shader APIs.
void fullScreenTriangle(const Painter& p) {
    const gl::Api& gl = p.gl;
    if (!gl.es() && !p.shaders()) {
        gl.Begin(GL_TRIANGLES);
        gl.Vertex2f(-1, -1);
        gl.Vertex2f(3, -1);
        gl.Vertex2f(-1, 3);
        gl.End();
        return;
    }
    static constexpr GLfloat kTriangle[] = {-1, -1, 3, -1, -1, 3};
    p.vertices(GL_TRIANGLES, 2, kTriangle, 3);
}

void shade(const Painter& p, Method m, const ClipTriangles& volumes, std::uint8_t alpha) {
    const gl::Api& gl = p.gl;
    gl.Enable(GL_STENCIL_TEST);
    gl.StencilFunc(GL_NOTEQUAL, 0, 0xFF);
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    p.color(0, 0, 0, alpha);
    if (m == Method::Overlay) {
        gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        gl.Disable(GL_DEPTH_TEST);
        if (!p.shaders()) {
            gl.MatrixMode(GL_PROJECTION);
            gl.LoadIdentity();
            gl.MatrixMode(GL_MODELVIEW);
            gl.LoadIdentity();
        }
        fullScreenTriangle(p);
        gl.Enable(GL_DEPTH_TEST);
    } else {
        // The first volume fragment in front of the scene blends and clears the stencil, so
        // every shadowed pixel is darkened exactly once.
        gl.DepthMask(GL_FALSE);
        gl.StencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
        gl.Disable(GL_CULL_FACE);
        drawTriangles(p, volumes, false);
        gl.DepthMask(GL_TRUE);
    }
    gl.Disable(GL_BLEND);
    gl.Disable(GL_STENCIL_TEST);
}

core::Image8 composite(const core::Image8& base, const core::Image8& shadow,
                       const core::Image8& excluded, std::array<std::uint8_t, 4> color) {
    core::Image8 out = base;
    const double a = color[3] / 255.0;
    for (std::size_t p = 0; p < shadow.pixelCount(); ++p) {
        if (excluded.data[p]) {
            for (int c = 0; c < 3; ++c) out.data[4 * p + c] = 128;
            continue;
        }
        if (!shadow.data[p]) continue;
        for (int c = 0; c < 4; ++c)
            out.data[4 * p + c] = static_cast<std::uint8_t>(
                std::lround(base.data[4 * p + c] * (1 - a) + color[c] * a));
    }
    return out;
}

// The scene every shading case draws, and the INVERT mask the reference expects of it.
struct MaskedScene {
    rs::ShadowScene geometry;
    rs::ExpectedStencil mask;
};
MaskedScene lowLightScene(CaseContext& ctx) {
    const int w = ctx.width(), h = ctx.height();
    GLint subpixelBits = 4;
    ctx.gl.GetIntegerv(GL_SUBPIXEL_BITS, &subpixelBits);
    const rs::RasterSettings raster{w, h, rs::edgeMarginFor(subpixelBits), false, true};
    // The low light: the sphere's volume crosses the box, so parity and counts part ways.
    const rs::SceneSpec spec = rs::groundSphereBoxScenes()[1];
    auto t = ctx.phase(Phase::Reference);
    MaskedScene s;
    s.geometry = rs::buildShadowScene(spec, {}, w, h);
    s.mask = rs::expectedStencil(s.geometry.scene, raster, s.geometry.volumes, raster,
                                 rs::Technique::InvertDepthPass);
    return s;
}

// The counts over all opacities, written into the verdict at once.
struct ShadeMetrics {
    std::size_t mismatches = 0;
    std::map<int, double> maxErrorByAlpha;
    std::string firstFailure;  // the first opacity with wrong pixels, and where
    std::string firstPass;     // what the first matching opacity compared

    void add(std::uint8_t alpha, const analysis::stencil::BlendDiff& diff) {
        maxErrorByAlpha[alpha] = diff.maxError;
        mismatches += diff.mismatches;
        if (diff.mismatches && firstFailure.empty())
            firstFailure =
                fmt::format("alpha {}/255: {}", alpha, analysis::stencil::describe(diff));
        if (!diff.mismatches && firstPass.empty()) firstPass = analysis::stencil::describe(diff);
    }
    void writeTo(Verdict& v) const {
        for (const auto& [alpha, error] : maxErrorByAlpha)
            v.metrics[fmt::format("max_error_alpha{}", alpha)] = error;
        v.metrics["mismatched_pixels"] = static_cast<double>(mismatches);
    }
};

// The shadow shaded at one opacity: the diff against the composite, the images saved.
analysis::stencil::BlendDiff shadeOnce(CaseContext& ctx, const Painter& p, Method m,
                                       const MaskedScene& s, std::uint8_t alpha, bool first) {
    const auto& gl = ctx.gl;
    const std::array<std::uint8_t, 4> color{0, 0, 0, alpha};
    {
        auto t = ctx.phase(Phase::Render);
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        drawScene(p, s.geometry.scene);
        stencilInvertMask(p, s.geometry.volumes);
    }
    const core::Image8 base = ctx.readColor();
    {
        auto t = ctx.phase(Phase::Render);
        shade(p, m, s.geometry.volumes, alpha);
    }
    const core::Image8 actual = ctx.readColor();
    analysis::stencil::BlendDiff diff;
    {
        auto t = ctx.phase(Phase::Analysis);
        diff = analysis::stencil::compareComposite(actual, base, s.mask.stencil, s.mask.excluded,
                                                   color);
    }
    const std::string suffix = fmt::format("_alpha{}", alpha);
    ctx.savePng("actual" + suffix, actual);
    ctx.savePng("expected" + suffix, composite(base, s.mask.stencil, s.mask.excluded, color),
                "expected: the exact blend where the reference marks shadow (within the bound "
                "the message gives), the scene unchanged elsewhere (exactly); grey where excluded");
    ctx.savePng("error" + suffix, diff.errorMap);
    if (first) {
        ctx.savePng("scene", base);
        ctx.savePng("stencil_expected",
                    analysis::stencil::falseColor(s.mask.stencil, &s.mask.excluded));
    }
    return diff;
}

// The sections a shading message cites on the case's API.
std::string shadeSource(const CaseContext& ctx, const char* func, const char* blend) {
    if (shaderOnly(ctx.api()))
        return citedForShaders(ctx.api(),
                               fmt::format("{{stencil}} ({}), {{blend}} ({})", func, blend));
    return ctx.es() ? fmt::format("es_full_spec_1.1 4.1.5 ({}), 4.1.7 ({})", func, blend)
                    : fmt::format("glspec21 4.1.5 ({}), 4.1.8 ({})", func, blend);
}

Verdict runShade(CaseContext& ctx, Method m, std::span<const std::uint8_t> alphas) {
    const Painter painter(ctx);
    if (auto failed = painter.failure(ctx)) return *failed;
    const MaskedScene scene = lowLightScene(ctx);
    ShadeMetrics metrics;
    for (std::size_t i = 0; i < alphas.size(); ++i)
        metrics.add(alphas[i], shadeOnce(ctx, painter, m, scene, alphas[i], i == 0));
    Verdict v =
        metrics.mismatches
            ? Verdict::fail(fmt::format(
                  "shadowed image differs from base*(1-a) + shadow*a where the INVERT "
                  "mask is set (unchanged elsewhere): {}; {}",
                  metrics.firstFailure, shadeSource(ctx, "StencilFunc NOTEQUAL", "blending")))
            : Verdict::pass(fmt::format("{} opacities: {}", alphas.size(), metrics.firstPass));
    metrics.writeTo(v);
    return v;
}

// The scene's flat colours split into an ambient third and the direct rest, so the two add up to
// the single-pass colour exactly; ambient carries alpha 255, direct 0.
void splitLight(const ClipTriangles& scene, ClipTriangles& ambient, ClipTriangles& direct) {
    ambient = direct = scene;
    for (std::size_t v = 0; v < scene.colors.size(); ++v) {
        for (int c = 0; c < 3; ++c) {
            const int full = scene.colors[v][c];
            ambient.colors[v][c] = static_cast<std::uint8_t>(full / 3);
            direct.colors[v][c] = static_cast<std::uint8_t>(full - full / 3);
        }
        ambient.colors[v][3] = 255;
        direct.colors[v][3] = 0;
    }
}

// The direct light added (BlendFunc(ONE, ONE)) onto the ambient pass with DepthFunc(EQUAL), only
// where the stencil is clear.
void addDirectWhereClear(const Painter& p, const ClipTriangles& direct) {
    const gl::Api& gl = p.gl;
    gl.Enable(GL_STENCIL_TEST);
    gl.StencilFunc(GL_EQUAL, 0, 0xFF);
    gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_ONE, GL_ONE);
    gl.Enable(GL_DEPTH_TEST);
    // Invariance (glspec21 appendix A) gives the same vertices the same depths: EQUAL picks
    // exactly the surface the ambient pass left.
    gl.DepthFunc(GL_EQUAL);
    gl.DepthMask(GL_FALSE);
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_BACK);
    p.flat(true);
    drawTriangles(p, direct, true);
    p.flat(false);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_CULL_FACE);
}

// Ambient everywhere, then the direct light where the stencil is clear.
Verdict runMultipass(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    const Painter painter(ctx);
    if (auto failed = painter.failure(ctx)) return *failed;
    const auto [geometry, mask] = lowLightScene(ctx);
    ClipTriangles ambient, direct;
    {
        auto t = ctx.phase(Phase::Reference);
        splitLight(geometry.scene, ambient, direct);
    }
    {
        auto t = ctx.phase(Phase::Render);
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        drawScene(painter, direct);
    }
    const core::Image8 directImage = ctx.readColor();
    {
        auto t = ctx.phase(Phase::Render);
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        drawScene(painter, ambient);
        stencilInvertMask(painter, geometry.volumes);
    }
    const core::Image8 ambientImage = ctx.readColor();
    {
        auto t = ctx.phase(Phase::Render);
        addDirectWhereClear(painter, direct);
    }
    const core::Image8 actual = ctx.readColor();
    analysis::stencil::BlendDiff diff;
    {
        auto t = ctx.phase(Phase::Analysis);
        diff = analysis::stencil::compareAdditive(actual, ambientImage, directImage, mask.stencil,
                                                  mask.excluded);
    }
    ctx.savePng("actual", actual);
    ctx.savePng("expected",
                analysis::stencil::additiveComposite(ambientImage, directImage, mask.stencil,
                                                     mask.excluded),
                "expected: ambient + direct where the reference mask is clear (within the bound "
                "the message gives), ambient alone where it is set (exactly); grey where "
                "excluded");
    ctx.savePng("error", diff.errorMap);
    ctx.savePng("ambient", ambientImage);
    ctx.savePng("direct", directImage);
    ctx.savePng("stencil_expected", analysis::stencil::falseColor(mask.stencil, &mask.excluded));
    Verdict v = diff.mismatches == 0
                    ? Verdict::pass(analysis::stencil::describe(diff))
                    : Verdict::fail(fmt::format(
                          "multi-pass image differs from ambient + direct where the INVERT mask "
                          "is clear (ambient alone where it is set): {}; {}",
                          analysis::stencil::describe(diff),
                          shadeSource(ctx, "StencilFunc EQUAL 0", "BlendFunc ONE, ONE; clamped")));
    v.metrics["mismatched_pixels"] = static_cast<double>(diff.mismatches);
    v.metrics["max_error"] = diff.maxError;
    return v;
}

struct ShadeCase {
    const char* name;
    const char* text;
    Method method;
    std::span<const std::uint8_t> alphas;  // the shadow's opacities, out of 255 (not Multipass)

    std::string id() const { return std::string("stencil.shade.") + name; }
    std::string description() const { return text; }
    Requirements requirements() const { return none(); }
    // Every method is one-sided stencil and blending: core ES 1.1 (es_full_spec_1.1 4.1.5, 4.1.7),
    // ES 3 and the core profile (drawn through the GLSL program there).
    std::vector<ClientApi> apis() const { return apisOf(true, true); }
    Requirements requirements(ClientApi api) const { return needsOn(api, none, none, shaderCore); }
};

constexpr std::uint8_t kHalf[] = {128};
constexpr std::uint8_t kStrongHalfFaint[] = {217, 128, 13};

constexpr ShadeCase kShadeCases[] = {
    {"overlay", "A full-screen black quad at 50% alpha blended where the INVERT mask is set",
     Method::Overlay, kHalf},
    {"multipass",
     "Ambient everywhere, direct light added only where the INVERT mask is clear",
     Method::Multipass,
     {}},
    {"volume_again",
     "The volume drawn again into colour at 85%, 50% and 5% alpha where the mask is set",
     Method::VolumeAgain, kStrongHalfFaint},
};

}  // namespace

void addShade(Registry& r) {
    addRows(r, kShadeCases, [](CaseContext& ctx, const ShadeCase& c) {
        return c.method == Method::Multipass ? runMultipass(ctx)
                                             : runShade(ctx, c.method, c.alphas);
    });
}

}  // namespace glassay::cases::stencil
