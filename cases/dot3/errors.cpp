// The group dot3.errors: the tokens COMBINE_ALPHA and OPERANDn_ALPHA must reject, and that a
// rejected call leaves the state as it was. On OpenGL ES 1.1 also what its tables leave out that
// desktop GL has: TEXTUREn sources without OES_texture_env_crossbar, the desktop-only combiner
// tokens and the texture-filter-control target (es_full_spec_1.1 2.5: INVALID_ENUM for a token
// the command does not list).
#include <vector>

#include <fmt/format.h>

#include "cases/common/rules.hpp"
#include "cases/dot3/combine_gl.hpp"
#include "cases/dot3/requirements.hpp"
#include "cases/dot3/rows.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::dot3 {

namespace {

Verdict alphaRejectsDot3(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    const bool es = ctx.es();
    Rules rules(gl);
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    std::vector<GLenum> tokens = {GL_DOT3_RGB, GL_DOT3_RGBA};
    if (ctx.glInfo.has("GL_EXT_texture_env_dot3"))
        tokens.insert(tokens.end(), {GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT});
    rules.rule("combine_alpha_rejects_dot3",
               "COMBINE_ALPHA rejects DOT3_RGB and DOT3_RGBA with INVALID_ENUM and keeps MODULATE");
    for (GLenum t : tokens) {
        GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_ENUM,
                                gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, static_cast<GLint>(t)),
                                "t = " + tokenName(t),
                                es ? "es_full_spec_1.1 table 3.17 (COMBINE_ALPHA has no DOT3), 2.5"
                                   : "ARB_texture_env_dot3, Errors and revision 01/05/15; glspec21 "
                                     "table 3.23 (COMBINE_ALPHA has no DOT3)");
        rules.expectEnum(
            fmt::format("GetTexEnviv(COMBINE_ALPHA) after the rejected {}", tokenName(t)),
            texEnvInt(gl, GL_COMBINE_ALPHA), GL_MODULATE,
            es ? "es_full_spec_1.1 2.5 (a command that generates an error has no effect)"
               : "glspec21 2.5 (a command that generates an error has no effect)");
    }
    rules.rule("operand_alpha_rejects_src_color",
               "OPERANDn_ALPHA rejects SRC_COLOR with INVALID_ENUM");
    for (GLenum pname : {GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA}) {
        GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_ENUM,
                                gl.TexEnvi(GL_TEXTURE_ENV, pname, GL_SRC_COLOR),
                                "pname = " + tokenName(pname),
                                es ? "es_full_spec_1.1 table 3.19 (OPERANDn_ALPHA takes SRC_ALPHA "
                                     "or ONE_MINUS_SRC_ALPHA), 2.5"
                                   : "ARB_texture_env_combine, Errors (OPERANDn_ALPHA takes "
                                     "SRC_ALPHA or ONE_MINUS_SRC_ALPHA)");
    }
    return rules.verdict(
        "COMBINE_ALPHA rejects the DOT3 tokens and OPERANDn_ALPHA rejects "
        "SRC_COLOR with INVALID_ENUM");
}

// TEXTUREn as a source: accepted where OES_texture_env_crossbar is exposed (extension pack,
// chapter 2, table 2.1), INVALID_ENUM where it is not (ES 1.1 table 3.18 lists no TEXTUREn;
// appendix D.2). Either way the state reads back consistently.
Verdict esCrossbarSources(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    const bool crossbar = ctx.glInfo.has("GL_OES_texture_env_crossbar");
    constexpr const char* kSource =
        "es_full_spec_1.1 table 3.18 and appendix D.2; OES_texture_env_crossbar (extension pack, "
        "chapter 2, table 2.1)";
    gl.ActiveTexture(GL_TEXTURE1);
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    for (GLenum src : {GL_TEXTURE0, GL_TEXTURE1}) {
        GLASSAY_EXPECT_ERROR_AT(rules, crossbar ? GL_NO_ERROR : GL_INVALID_ENUM,
                                gl.TexEnvi(GL_TEXTURE_ENV, GL_SRC0_RGB, static_cast<GLint>(src)),
                                "src = " + tokenName(src), kSource);
        rules.expectEnum(fmt::format("GetTexEnviv(SRC0_RGB) after setting {}", tokenName(src)),
                         texEnvInt(gl, GL_SRC0_RGB), crossbar ? src : GL_TEXTURE, kSource);
    }
    gl.ActiveTexture(GL_TEXTURE0);
    Verdict v = rules.verdict(crossbar ? "TEXTUREn sources are accepted (OES_texture_env_crossbar)"
                                       : "TEXTUREn sources are rejected without the crossbar");
    v.info["choice.crossbar"] = crossbar ? "OES_texture_env_crossbar exposed" : "not exposed";
    return v;
}

// Tokens desktop GL or its extensions accept that ES 1.1's TexEnv does not list, each checked
// only where no exposed extension adds it.
struct EsForeignToken {
    GLenum target, pname;
    GLint param;
    const char* what;
    const char* addedBy;  // an extension that would make the token legal
};
constexpr EsForeignToken kEsForeignTokens[] = {
    {GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE_ADD_ATI, "COMBINE_RGB MODULATE_ADD_ATI",
     "GL_ATI_texture_env_combine3"},
    {GL_TEXTURE_ENV, GL_SRC0_RGB, GL_ZERO, "SRC0_RGB ZERO", "GL_ATI_texture_env_combine3"},
    {GL_TEXTURE_ENV, GL_SOURCE3_RGB_NV, GL_TEXTURE, "pname SOURCE3_RGB_NV",
     "GL_NV_texture_env_combine4"},
    {GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0, "target TEXTURE_FILTER_CONTROL",
     "GL_EXT_texture_lod_bias"},
};

Verdict esRejectsDesktopTokens(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    constexpr const char* kSource =
        "es_full_spec_1.1 3.7.12 (target TEXTURE_ENV; the pnames and values of tables 3.17-3.19) "
        "and 2.5 (INVALID_ENUM, the call has no effect)";
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    int checked = 0;
    for (const auto& t : kEsForeignTokens) {
        if (ctx.glInfo.has(t.addedBy)) continue;
        ++checked;
        GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_ENUM, gl.TexEnvi(t.target, t.pname, t.param),
                                t.what, kSource);
    }
    rules.expectEnum("GetTexEnviv(COMBINE_RGB) after the rejected calls",
                     texEnvInt(gl, GL_COMBINE_RGB), GL_MODULATE, kSource);
    rules.expectEnum("GetTexEnviv(SRC0_RGB) after the rejected calls", texEnvInt(gl, GL_SRC0_RGB),
                     GL_TEXTURE, kSource);
    Verdict v = rules.verdict(fmt::format(
        "{} desktop-only TexEnv tokens give INVALID_ENUM and leave the state as it was", checked));
    v.metrics["tokens_checked"] = checked;
    return v;
}

struct ErrorCase : GroupRow<ErrorCase> {
    static constexpr const char* kGroup = "errors";
    Verdict (*check)(CaseContext&);
};

constexpr ErrorCase kErrorCases[] = {
    {{"combine_alpha_rejects_dot3",
      "DOT3 tokens for COMBINE_ALPHA and SRC_COLOR for OPERANDn_ALPHA give INVALID_ENUM",
      combineDot3Requirements, esCombineRequirements},
     alphaRejectsDot3},
    {{"crossbar_sources",
      "TEXTUREn as SRCn_RGB: accepted with OES_texture_env_crossbar, INVALID_ENUM without it",
      nullptr, esCombineRequirements},
     esCrossbarSources},
    {{"desktop_tokens",
      "Combiner tokens and targets only desktop GL has (ATI/NV combiners, TEXTURE_FILTER_CONTROL) "
      "give INVALID_ENUM on ES 1.1",
      nullptr, esCombineRequirements},
     esRejectsDesktopTokens},
};

Verdict runError(CaseContext& ctx, const ErrorCase& c) {
    return c.check(ctx);
}

}  // namespace

void addErrors(Registry& r) {
    addRows(r, kErrorCases, runError);
}

}  // namespace glassay::cases::dot3
