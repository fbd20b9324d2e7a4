// The limits and texture-environment state DOT3 bump mapping depends on (ARB/EXT
// texture_env_combine and texture_env_dot3; glspec21 3.8.13, table 3.20).
#include <fmt/format.h>

#include "cases/all_cases.hpp"
#include "cases/common/rules.hpp"
#include "harness/gl/enum_names.hpp"
#include "reference/spec_minimums.hpp"

namespace glassay::cases {

namespace {

const std::vector<Requirement> kMultitexture = {{{1, 3}, {}}, {{1, 0}, {"GL_ARB_multitexture"}}};
const std::vector<Requirement> kArbDot3 = {
    {{1, 3}, {}}, {{1, 0}, {"GL_ARB_texture_env_combine", "GL_ARB_texture_env_dot3"}}};
const std::vector<Requirement> kExtDot3 = {
    {{1, 0}, {"GL_EXT_texture_env_combine", "GL_EXT_texture_env_dot3"}}};

Verdict textureUnits(CaseContext& ctx) {
    GLint units = 0;
    ctx.gl.GetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
    const auto& m = reference::kMaxTextureUnits;
    return atLeast(m.name, units, m.minimum, m.source);
}

// COMBINE with each DOT3 function is accepted and reads back, for one token set.
Verdict combineTokens(CaseContext& ctx, GLenum dot3Rgb, GLenum dot3Rgba, const char* source) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    rules.expectNoError("TexEnvi(TEXTURE_ENV_MODE, COMBINE)", source);
    for (GLenum fn : {dot3Rgb, dot3Rgba}) {
        const std::string call = fmt::format("TexEnvi(COMBINE_RGB, {})", gl::enumName(fn));
        gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, static_cast<GLint>(fn));
        rules.expectNoError(call, source);
        GLint got = 0;
        gl.GetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB, &got);
        rules.expectEnum("GetTexEnviv(COMBINE_RGB) after " + call, got, fn, source);
    }
    return rules.verdict("COMBINE_RGB accepts and returns DOT3_RGB and DOT3_RGBA");
}

Verdict arbTokens(CaseContext& ctx) {
    return combineTokens(ctx, GL_DOT3_RGB, GL_DOT3_RGBA, "ARB_texture_env_dot3; glspec21 3.8.13");
}

Verdict extTokens(CaseContext& ctx) {
    return combineTokens(ctx, GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT, "EXT_texture_env_dot3");
}

// RGB_SCALE and ALPHA_SCALE take 1, 2 or 4 and nothing else.
Verdict scaleValues(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    constexpr const char* kSource = "ARB_texture_env_combine, Errors; glspec21 3.8.13";
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    for (GLenum pname : {GL_RGB_SCALE, GL_ALPHA_SCALE}) {
        const char* name = pname == GL_RGB_SCALE ? "RGB_SCALE" : "ALPHA_SCALE";
        for (float scale : reference::kCombineScales) {
            gl.TexEnvf(GL_TEXTURE_ENV, pname, scale);
            rules.expectNoError(fmt::format("TexEnvf({}, {})", name, scale), kSource);
            GLfloat got = 0;
            gl.GetTexEnvfv(GL_TEXTURE_ENV, pname, &got);
            rules.expectFloat(fmt::format("GetTexEnvfv({}) after setting {}", name, scale), got,
                              scale, kSource);
        }
        gl.TexEnvf(GL_TEXTURE_ENV, pname, 3.0f);
        rules.expectError(GL_INVALID_VALUE, fmt::format("TexEnvf({}, 3.0)", name), kSource);
    }
    return rules.verdict("RGB_SCALE and ALPHA_SCALE accept 1, 2, 4 and reject 3");
}

}  // namespace

void addDot3Limits(Registry& r) {
    r.add(
        {"dot3.limits.texture_units",
         "MAX_TEXTURE_UNITS is at least 2, enough for the two-stage DOT3 pipeline", kMultitexture},
        textureUnits);
    r.add({"dot3.limits.arb_tokens",
           "COMBINE_RGB accepts DOT3_RGB and DOT3_RGBA (ARB tokens) and reads them back", kArbDot3},
          arbTokens);
    r.add({"dot3.limits.ext_tokens",
           "COMBINE_RGB_EXT accepts DOT3_RGB_EXT and DOT3_RGBA_EXT and reads them back", kExtDot3},
          extTokens);
    r.add({"dot3.limits.scale_values",
           "RGB_SCALE and ALPHA_SCALE accept 1, 2 and 4 and reject other values", kArbDot3},
          scaleValues);
}

}  // namespace glassay::cases
