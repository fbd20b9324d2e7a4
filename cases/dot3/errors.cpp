// The group dot3.errors: the tokens COMBINE_ALPHA and OPERANDn_ALPHA must reject, and that a
// rejected call leaves the state as it was.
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
    Rules rules(gl);
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    std::vector<GLenum> tokens = {GL_DOT3_RGB, GL_DOT3_RGBA};
    if (ctx.glInfo.has("GL_EXT_texture_env_dot3"))
        tokens.insert(tokens.end(), {GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT});
    for (GLenum t : tokens) {
        GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_ENUM,
                                gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, static_cast<GLint>(t)),
                                "t = " + tokenName(t),
                                "ARB_texture_env_dot3, Errors and revision 01/05/15; glspec21 "
                                "table 3.23 (COMBINE_ALPHA has no DOT3)");
        rules.expectEnum(
            fmt::format("GetTexEnviv(COMBINE_ALPHA) after the rejected {}", tokenName(t)),
            texEnvInt(gl, GL_COMBINE_ALPHA), GL_MODULATE,
            "glspec21 2.5 (a command that generates an error has no effect)");
    }
    for (GLenum pname : {GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA}) {
        GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_ENUM,
                                gl.TexEnvi(GL_TEXTURE_ENV, pname, GL_SRC_COLOR),
                                "pname = " + tokenName(pname),
                                "ARB_texture_env_combine, Errors (OPERANDn_ALPHA takes SRC_ALPHA "
                                "or ONE_MINUS_SRC_ALPHA)");
    }
    return rules.verdict(
        "COMBINE_ALPHA rejects the DOT3 tokens and OPERANDn_ALPHA rejects "
        "SRC_COLOR with INVALID_ENUM");
}

struct ErrorCase : GroupRow<ErrorCase> {
    static constexpr const char* kGroup = "errors";
    Verdict (*check)(CaseContext&);
};

constexpr ErrorCase kErrorCases[] = {
    {{"combine_alpha_rejects_dot3",
      "DOT3 tokens for COMBINE_ALPHA and SRC_COLOR for OPERANDn_ALPHA give INVALID_ENUM",
      combineDot3Requirements},
     alphaRejectsDot3},
};

Verdict runError(CaseContext& ctx, const ErrorCase& c) {
    return c.check(ctx);
}

}  // namespace

void addErrors(Registry& r) {
    addRows(r, kErrorCases, runError);
}

}  // namespace glassay::cases::dot3
