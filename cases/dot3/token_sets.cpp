// DOT3_RGB and DOT3_RGBA under the ARB and the EXT tokens with every RGB_SCALE and ALPHA_SCALE,
// all four channels per pixel: ARB_texture_env_dot3 multiplies the dot product by the scales,
// EXT_texture_env_dot3 does not (its 3.8.9 addition); DOT3_RGBA puts the dot product in alpha too.
#include <fmt/format.h>

#include "cases/dot3/combine_gl.hpp"
#include "cases/dot3/groups.hpp"
#include "cases/dot3/judge.hpp"
#include "cases/dot3/lattice_textures.hpp"
#include "cases/dot3/requirements.hpp"
#include "reference/dot3/expectation.hpp"

namespace glassay::cases {

namespace {

using namespace dot3;

const std::vector<Requirement> kExt = {
    {{1, 3}, {"GL_EXT_texture_env_combine", "GL_EXT_texture_env_dot3"}},
    {{1, 0}, {"GL_ARB_multitexture", "GL_EXT_texture_env_combine", "GL_EXT_texture_env_dot3"}}};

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

Verdict tokenSetCase(CaseContext& ctx, ref::TokenSet tokens, ref::Function fn, int rgbScale) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const bool ext = tokens == ref::TokenSet::Ext;
    const core::Image8 tex0 = vectorLattice(1, true), tex1 = vectorLattice(2, false);
    std::vector<std::vector<ref::Stage>> bands;
    for (int b = 0; b < kBands; ++b) bands.push_back(stagesFor(tokens, fn, rgbScale, 1 << b));

    core::Image8 actual;
    {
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
        actual = ctx.readColor();
    }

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
    const char* fnName = fn == ref::Function::Dot3Rgb ? "DOT3_RGB" : "DOT3_RGBA";
    Judgement j;
    j.rule = fmt::format(
        "{}{} of (texture 1, previous) with RGB_SCALE {} and ALPHA_SCALE 1, 2, 4 "
        "(bottom to top) gives {} ",
        fnName, ext ? "_EXT" : "", rgbScale,
        ext ? "the unscaled dot product" : "the dot product times the scale");
    j.rule += fn == ref::Function::Dot3Rgba ? "in all four channels"
                                            : "in RGB and COMBINE_ALPHA's result in alpha";
    j.section = ext ? "EXT_texture_env_dot3, 3.8.9 and table 3.20 (results not multiplied by "
                      "RGB_SCALE or ALPHA_SCALE)"
                    : "ARB_texture_env_dot3 table 3.20; glspec21 3.8.13 and table 3.23 (results "
                      "multiplied by RGB_SCALE and ALPHA_SCALE, then clamped)";
    j.drawnAt = [&](int, int y) {
        return describeStage(bands[bandOf(y, h)][1]) + " on unit 1 after REPLACE(TEXTURE)";
    };

    // DOT3_RGB_EXT: whether ALPHA_SCALE applies to COMBINE_ALPHA's result is not settled by the
    // EXT text; either reading passes (combiner.hpp, Freedom).
    ref::Freedom scaled, unscaled;
    unscaled.extDot3RgbScalesAlpha = false;
    const bool ambiguous = ext && fn == ref::Function::Dot3Rgb;
    core::ByteBounds bounds;
    {
        auto t = ctx.phase(Phase::Reference);
        bounds = ref::expectChain(w, h, setup, scaled);
    }
    if (ambiguous) {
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
        v.info["DOT3_RGB_EXT alpha"] =
            useAlt ? "COMBINE_ALPHA's result is not multiplied by ALPHA_SCALE"
                   : "COMBINE_ALPHA's result is multiplied by ALPHA_SCALE";
        return v;
    }
    return judge(ctx, actual, bounds, j);
}

}  // namespace

void addDot3TokenSets(Registry& r) {
    for (ref::TokenSet tokens : {ref::TokenSet::Arb, ref::TokenSet::Ext})
        for (ref::Function fn : {ref::Function::Dot3Rgb, ref::Function::Dot3Rgba})
            for (int scale : {1, 2, 4}) {
                const bool ext = tokens == ref::TokenSet::Ext;
                const char* fnId = fn == ref::Function::Dot3Rgb ? "dot3_rgb" : "dot3_rgba";
                r.add(
                    {fmt::format("dot3.{}.{}_scale{}", ext ? "ext" : "arb", fnId, scale),
                     fmt::format("{}{} with RGB_SCALE {} and ALPHA_SCALE 1, 2, 4: all four "
                                 "channels per pixel against the {} semantics",
                                 fn == ref::Function::Dot3Rgb ? "DOT3_RGB" : "DOT3_RGBA",
                                 ext ? "_EXT" : "", scale, ext ? "EXT (unscaled)" : "ARB (scaled)"),
                     ext ? kExt : combineDot3Requirements()},
                    [tokens, fn, scale](CaseContext& ctx) {
                        return tokenSetCase(ctx, tokens, fn, scale);
                    });
            }
}

}  // namespace glassay::cases
