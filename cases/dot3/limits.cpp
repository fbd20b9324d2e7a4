// The group dot3.limits: the limits and texture-environment state DOT3 bump mapping depends on
// (ARB/EXT texture_env_combine and texture_env_dot3; glspec21 3.8.13, table 3.20). On OpenGL ES
// 1.1 the DOT3 functions are core under their own tokens (es_full_spec_1.1 3.7.12, table 3.17):
// the ARB and EXT spellings are desktop extensions, tested on desktop only, and ES checks the core
// tokens instead.
#include <fmt/format.h>

#include "cases/common/rules.hpp"
#include "cases/dot3/requirements.hpp"
#include "cases/dot3/rows.hpp"
#include "harness/gl/enum_names.hpp"
#include "harness/registry.hpp"
#include "reference/spec_minimums.hpp"

namespace glassay::cases::dot3 {

namespace {

enum class LimitCheck {
    TextureUnits,  // MAX_TEXTURE_UNITS against the spec's minimum
    Tokens,        // COMBINE_RGB takes and returns one token set's DOT3 functions
    ScaleValues,   // RGB_SCALE and ALPHA_SCALE take 1, 2, 4 and nothing else
};

// The DOT3 function tokens of one token set and where the spec defines them.
struct Dot3Tokens {
    GLenum rgb, rgba;
    const char* source;
};
constexpr Dot3Tokens kArbTokens = {GL_DOT3_RGB, GL_DOT3_RGBA,
                                   "ARB_texture_env_dot3; glspec21 3.8.13"};
constexpr Dot3Tokens kExtTokens = {GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT, "EXT_texture_env_dot3"};
constexpr Dot3Tokens kEsTokens = {GL_DOT3_RGB, GL_DOT3_RGBA, "es_full_spec_1.1 3.7.12, table 3.17"};

struct LimitCase : GroupRow<LimitCase> {
    static constexpr const char* kGroup = "limits";
    LimitCheck check;
    const Dot3Tokens* tokens = nullptr;  // Tokens
};

constexpr LimitCase kLimitCases[] = {
    {{"texture_units", "MAX_TEXTURE_UNITS is at least 2, enough for the two-stage DOT3 pipeline",
      multitextureRequirements, esCombineRequirements},
     LimitCheck::TextureUnits},
    {{"arb_tokens", "COMBINE_RGB accepts DOT3_RGB and DOT3_RGBA (ARB tokens) and reads them back",
      arbDot3Requirements},
     LimitCheck::Tokens,
     &kArbTokens},
    {{"ext_tokens", "COMBINE_RGB_EXT accepts DOT3_RGB_EXT and DOT3_RGBA_EXT and reads them back",
      extDot3Requirements},
     LimitCheck::Tokens,
     &kExtTokens},
    {{"core_tokens", "COMBINE_RGB accepts the core DOT3_RGB and DOT3_RGBA and reads them back",
      nullptr, esCombineRequirements},
     LimitCheck::Tokens,
     &kEsTokens},
    {{"scale_values", "RGB_SCALE and ALPHA_SCALE accept 1, 2 and 4 and reject other values",
      arbDot3Requirements, esCombineRequirements},
     LimitCheck::ScaleValues},
};

Verdict textureUnits(CaseContext& ctx) {
    GLint units = 0;
    ctx.gl.GetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
    const auto& m = reference::kMaxTextureUnits;
    return atLeast(m.name, units, m.minimum, ctx.es() ? "es_full_spec_1.1 table 6.21" : m.source);
}

// COMBINE with each DOT3 function is accepted and reads back, for one token set.
Verdict combineTokens(CaseContext& ctx, const Dot3Tokens& tokens) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    GLASSAY_EXPECT_NO_ERROR(rules, gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE),
                            tokens.source);
    for (GLenum fn : {tokens.rgb, tokens.rgba}) {
        GLASSAY_EXPECT_ERROR_AT(rules, GL_NO_ERROR,
                                gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, static_cast<GLint>(fn)),
                                "fn = " + gl::enumName(fn), tokens.source);
        GLint got = 0;
        gl.GetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB, &got);
        rules.expectEnum(fmt::format("GetTexEnviv(COMBINE_RGB) after TexEnvi(COMBINE_RGB, {})",
                                     gl::enumName(fn)),
                         got, fn, tokens.source);
    }
    return rules.verdict("COMBINE_RGB accepts and returns DOT3_RGB and DOT3_RGBA");
}

// RGB_SCALE and ALPHA_SCALE take 1, 2 or 4 and nothing else.
Verdict scaleValues(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    const char* source = ctx.es() ? "es_full_spec_1.1 3.7.12 (RGB_SCALE and ALPHA_SCALE only "
                                    "1.0, 2.0 or 4.0, else INVALID_VALUE)"
                                  : "ARB_texture_env_combine, Errors; glspec21 3.8.13";
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    for (GLenum pname : {GL_RGB_SCALE, GL_ALPHA_SCALE}) {
        const char* name = pname == GL_RGB_SCALE ? "RGB_SCALE" : "ALPHA_SCALE";
        for (float scale : reference::kCombineScales) {
            GLASSAY_EXPECT_ERROR_AT(rules, GL_NO_ERROR, gl.TexEnvf(GL_TEXTURE_ENV, pname, scale),
                                    fmt::format("pname = {}, scale = {}", name, scale), source);
            GLfloat got = 0;
            gl.GetTexEnvfv(GL_TEXTURE_ENV, pname, &got);
            rules.expectFloat(fmt::format("GetTexEnvfv({}) after setting {}", name, scale), got,
                              scale, source);
        }
        GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_VALUE, gl.TexEnvf(GL_TEXTURE_ENV, pname, 3.0f),
                                fmt::format("pname = {}", name), source);
    }
    return rules.verdict("RGB_SCALE and ALPHA_SCALE accept 1, 2, 4 and reject 3");
}

Verdict runLimit(CaseContext& ctx, const LimitCase& c) {
    switch (c.check) {
        case LimitCheck::TextureUnits:
            return textureUnits(ctx);
        case LimitCheck::Tokens:
            return combineTokens(ctx, *c.tokens);
        case LimitCheck::ScaleValues:
            break;
    }
    return scaleValues(ctx);
}

}  // namespace

void addLimits(Registry& r) {
    addRows(r, kLimitCases, runLimit);
}

}  // namespace glassay::cases::dot3
