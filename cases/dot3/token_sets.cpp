// DOT3_RGB and DOT3_RGBA under the ARB and the EXT tokens with every RGB_SCALE and ALPHA_SCALE,
// all four channels per pixel: ARB_texture_env_dot3 multiplies the dot product by the scales,
// EXT_texture_env_dot3 does not (its 3.8.9 addition); DOT3_RGBA puts the dot product in alpha too.
#include "cases/dot3/token_sets.hpp"

#include <fmt/format.h>

#include "cases/dot3/combine_gl.hpp"
#include "cases/dot3/judge.hpp"
#include "cases/dot3/lattice_textures.hpp"
#include "cases/dot3/requirements.hpp"
#include "reference/dot3/expectation.hpp"

namespace glassay::cases::dot3 {

namespace {

constexpr int kBands = 3;  // ALPHA_SCALE 1, 2, 4 in horizontal bands
int bandOf(int y, int h) {
    for (int b = kBands - 1; b > 0; --b)
        if (y >= b * h / kBands) return b;
    return 0;
}

// Stage 0 passes texture 0 through exactly (REPLACE of an exact byte); stage 1 computes
// DOT3(texture 1, previous), and for DOT3_RGB alpha = texture 1 alpha * previous alpha.
std::vector<ref::Stage> stagesFor(ref::TokenSet tokens, ref::Function fn, int rgbScale,
                                  int alphaScale) {
    ref::Stage pass;
    pass.rgb = pass.alpha = ref::Function::Replace;
    ref::Stage dot;
    dot.tokens = tokens;
    dot.rgb = fn;
    dot.alpha = ref::Function::Modulate;  // initial sources: TEXTURE, PREVIOUS
    dot.rgbScale = rgbScale;
    dot.alphaScale = alphaScale;
    return {pass, dot};
}

const char* functionName(ref::Function fn) {
    return fn == ref::Function::Dot3Rgb ? "DOT3_RGB" : "DOT3_RGBA";
}

core::Image8 renderBands(CaseContext& ctx, const core::Image8& tex0, const core::Image8& tex1,
                         const std::vector<std::vector<ref::Stage>>& bands) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    auto t = ctx.phase(Phase::Render);
    windowProjection(gl, w, h);
    gl::Texture t0 = bindTexture(gl, 0, tex0), t1 = bindTexture(gl, 1, tex1);
    applyStage(gl, 0, bands[0][0]);
    const ref::Mesh quad = ref::gridMesh(0, 0, w, h, 1, {4, {255, 255, 255, 255}});
    gl.Enable(GL_SCISSOR_TEST);
    for (int b = 0; b < kBands; ++b) {
        gl.Scissor(0, b * h / kBands, w, (b + 1) * h / kBands - b * h / kBands);
        applyStage(gl, 1, bands[b][1]);
        drawMesh(gl, quad, 2, {0, 0, w, h});
    }
    gl.Disable(GL_SCISSOR_TEST);
    return ctx.readColor();
}

Judgement tokenSetJudgement(const TokenSetCase& c,
                            const std::vector<std::vector<ref::Stage>>& bands, int h) {
    const bool ext = c.tokens == ref::TokenSet::Ext;
    Judgement j;
    j.rule = fmt::format(
        "{}{} of (texture 1, previous) with RGB_SCALE {} and ALPHA_SCALE 1, 2, 4 "
        "(bottom to top) gives {} ",
        functionName(c.function), ext ? "_EXT" : "", c.rgbScale,
        ext ? "the unscaled dot product" : "the dot product times the scale");
    j.rule += c.function == ref::Function::Dot3Rgba ? "in all four channels"
                                                    : "in RGB and COMBINE_ALPHA's result in alpha";
    j.section = ext ? "EXT_texture_env_dot3, 3.8.9 and table 3.20 (results not multiplied by "
                      "RGB_SCALE or ALPHA_SCALE)"
                    : "ARB_texture_env_dot3 table 3.20; glspec21 3.8.13 and table 3.23 (results "
                      "multiplied by RGB_SCALE and ALPHA_SCALE, then clamped)";
    if (c.es)
        j.section =
            "es_full_spec_1.1 3.7.12 and table 3.17 (DOT3_RGB / DOT3_RGBA results multiplied by "
            "RGB_SCALE and ALPHA_SCALE, then clamped)";
    j.drawnAt = [&bands, h](int, int y) {
        return describeStage(bands[bandOf(y, h)][1]) + " on unit 1 after REPLACE(TEXTURE)";
    };
    return j;
}

}  // namespace

std::string TokenSetCase::id() const {
    return fmt::format("dot3.{}.{}_scale{}",
                       es                             ? "core"
                       : tokens == ref::TokenSet::Ext ? "ext"
                                                      : "arb",
                       function == ref::Function::Dot3Rgb ? "dot3_rgb" : "dot3_rgba", rgbScale);
}

std::string TokenSetCase::description() const {
    const bool ext = tokens == ref::TokenSet::Ext;
    return fmt::format(
        "{}{} with RGB_SCALE {} and ALPHA_SCALE 1, 2, 4: all four channels per pixel against the "
        "{} semantics",
        functionName(function), ext ? "_EXT" : "", rgbScale,
        es    ? "core ES 1.1 (scaled)"
        : ext ? "EXT (unscaled)"
              : "ARB (scaled)");
}

Requirements TokenSetCase::requirements() const {
    if (es) return esCombineRequirements();
    return tokens == ref::TokenSet::Ext ? extDot3MultitextureRequirements()
                                        : combineDot3Requirements();
}

Verdict tokenSetCase(CaseContext& ctx, const TokenSetCase& c) {
    const int w = ctx.width(), h = ctx.height();
    const bool ext = c.tokens == ref::TokenSet::Ext;
    const core::Image8 tex0 = vectorLattice(1, true), tex1 = vectorLattice(2, false);
    std::vector<std::vector<ref::Stage>> bands;
    for (int b = 0; b < kBands; ++b)
        bands.push_back(stagesFor(c.tokens, c.function, c.rgbScale, 1 << b));
    const core::Image8 actual = renderBands(ctx, tex0, tex1, bands);

    const ref::ColorInterval white = ref::bytesColor(255, 255, 255, 255);  // not per pixel
    const ref::NearestTexels texels0(tex0, {0, 0, w, h}, w, h), texels1(tex1, {0, 0, w, h}, w, h);
    auto setup = [&](int x, int y) {
        ref::PixelSetup p;
        p.stages = &bands[bandOf(y, h)];
        p.fragment.textures[0] = texels0.at(x, y);
        p.fragment.textures[1] = texels1.at(x, y);
        p.fragment.primary = white;
        return p;
    };
    const Judgement j = tokenSetJudgement(c, bands, h);

    // DOT3_RGB_EXT: whether ALPHA_SCALE applies to COMBINE_ALPHA's result is not settled by the
    // EXT text; either reading passes (combiner.hpp, Freedom).
    ref::Freedom scaled, unscaled;
    unscaled.extDot3RgbScalesAlpha = false;
    const bool ambiguous = ext && c.function == ref::Function::Dot3Rgb;
    core::ByteBounds bounds;
    {
        auto t = ctx.phase(Phase::Reference);
        bounds = ref::expectChain(w, h, setup, scaled);
    }
    if (!ambiguous) return judge(ctx, actual, bounds, j);
    core::ByteBounds alt;
    {
        auto t = ctx.phase(Phase::Reference);
        alt = ref::expectChain(w, h, setup, unscaled);
    }
    bool useAlt = false;
    {
        auto t = ctx.phase(Phase::Analysis);
        useAlt = analysis::dot3::checkBounds(actual, alt).failing <
                 analysis::dot3::checkBounds(actual, bounds).failing;
    }
    Verdict v = judge(ctx, actual, useAlt ? alt : bounds, j);
    // A choice the spec leaves open: under "choice." so the report's table of choices lists it.
    v.info["choice.dot3_rgb_ext_alpha_scale"] =
        useAlt ? "COMBINE_ALPHA's result is not multiplied by ALPHA_SCALE"
               : "COMBINE_ALPHA's result is multiplied by ALPHA_SCALE";
    return v;
}

}  // namespace glassay::cases::dot3
