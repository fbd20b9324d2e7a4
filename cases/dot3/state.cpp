// Texture-environment state and errors of COMBINE and DOT3: initial values, round trips, and the
// tokens COMBINE_ALPHA and OPERANDn_ALPHA must reject.
#include <fmt/format.h>

#include "cases/common/rules.hpp"
#include "cases/dot3/combine_gl.hpp"
#include "cases/dot3/groups.hpp"
#include "cases/dot3/requirements.hpp"
#include "harness/gl/enum_names.hpp"

namespace glassay::cases {

namespace {

GLint envInt(const gl::Api& gl, GLenum pname) {
    GLint v = -1;
    gl.GetTexEnviv(GL_TEXTURE_ENV, pname, &v);
    return v;
}

struct EnumState {
    GLenum pname;
    const char* name;
    GLenum initial, other;
};

// glspec21 3.8.13 (last paragraph) and table 6.2x (Texture Environment and Generation).
constexpr EnumState kEnumState[] = {
    {GL_COMBINE_RGB, "COMBINE_RGB", GL_MODULATE, GL_DOT3_RGBA},
    {GL_COMBINE_ALPHA, "COMBINE_ALPHA", GL_MODULATE, GL_SUBTRACT},
    {GL_SRC0_RGB, "SRC0_RGB", GL_TEXTURE, GL_CONSTANT},
    {GL_SRC1_RGB, "SRC1_RGB", GL_PREVIOUS, GL_PRIMARY_COLOR},
    {GL_SRC2_RGB, "SRC2_RGB", GL_CONSTANT, GL_TEXTURE},
    {GL_SRC0_ALPHA, "SRC0_ALPHA", GL_TEXTURE, GL_PREVIOUS},
    {GL_SRC1_ALPHA, "SRC1_ALPHA", GL_PREVIOUS, GL_CONSTANT},
    {GL_SRC2_ALPHA, "SRC2_ALPHA", GL_CONSTANT, GL_PRIMARY_COLOR},
    {GL_OPERAND0_RGB, "OPERAND0_RGB", GL_SRC_COLOR, GL_ONE_MINUS_SRC_ALPHA},
    {GL_OPERAND1_RGB, "OPERAND1_RGB", GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR},
    {GL_OPERAND2_RGB, "OPERAND2_RGB", GL_SRC_ALPHA, GL_SRC_COLOR},
    {GL_OPERAND0_ALPHA, "OPERAND0_ALPHA", GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA},
    {GL_OPERAND1_ALPHA, "OPERAND1_ALPHA", GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA},
    {GL_OPERAND2_ALPHA, "OPERAND2_ALPHA", GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA},
};
constexpr const char* kStateSource =
    "glspec21 3.8.13 and table 6.2x; ARB_texture_env_combine, New State";

Verdict initialState(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    for (const auto& s : kEnumState)
        rules.expectEnum(fmt::format("GetTexEnviv({}) in a new context", s.name),
                         envInt(gl, s.pname), s.initial, kStateSource);
    for (GLenum pname : {GL_RGB_SCALE, GL_ALPHA_SCALE}) {
        GLfloat v = -1;
        gl.GetTexEnvfv(GL_TEXTURE_ENV, pname, &v);
        rules.expectFloat(fmt::format("GetTexEnvfv({}) in a new context", dot3::tokenName(pname)),
                          v, 1.0f, kStateSource);
    }
    rules.expectNoError("GetTexEnviv / GetTexEnvfv of the combiner state", kStateSource);
    return rules.verdict("every combiner parameter starts at its initial value");
}

Verdict roundTrip(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    gl.ActiveTexture(GL_TEXTURE1);
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    for (const auto& s : kEnumState) {
        gl.TexEnvi(GL_TEXTURE_ENV, s.pname, static_cast<GLint>(s.other));
        rules.expectNoError(fmt::format("TexEnvi({}, {})", s.name, dot3::tokenName(s.other)),
                            kStateSource);
        rules.expectEnum(
            fmt::format("GetTexEnviv({}) after setting {}", s.name, dot3::tokenName(s.other)),
            envInt(gl, s.pname), s.other, kStateSource);
    }
    const GLfloat color[4] = {0.25f, 0.5f, 0.75f, 1.0f};
    gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color);
    GLfloat got[4] = {-1, -1, -1, -1};
    gl.GetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, got);
    for (int i = 0; i < 4; ++i)
        rules.expectFloat(fmt::format("GetTexEnvfv(TEXTURE_ENV_COLOR)[{}]", i), got[i], color[i],
                          kStateSource);
    // Unit 0 keeps its own environment (the state is per texture unit, table 6.2x "2* x").
    gl.ActiveTexture(GL_TEXTURE0);
    rules.expectEnum("GetTexEnviv(COMBINE_RGB) of unit 0 after setting unit 1",
                     envInt(gl, GL_COMBINE_RGB), GL_MODULATE, kStateSource);
    return rules.verdict("every combiner parameter reads back what was set, per unit");
}

Verdict alphaRejectsDot3(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    std::vector<GLenum> tokens = {GL_DOT3_RGB, GL_DOT3_RGBA};
    if (ctx.glInfo.has("GL_EXT_texture_env_dot3"))
        tokens.insert(tokens.end(), {GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT});
    for (GLenum t : tokens) {
        gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, static_cast<GLint>(t));
        rules.expectError(GL_INVALID_ENUM,
                          fmt::format("TexEnvi(COMBINE_ALPHA, {})", dot3::tokenName(t)),
                          "ARB_texture_env_dot3, Errors and revision 01/05/15; glspec21 table "
                          "3.23 (COMBINE_ALPHA has no DOT3)");
        rules.expectEnum(
            fmt::format("GetTexEnviv(COMBINE_ALPHA) after the rejected {}", dot3::tokenName(t)),
            envInt(gl, GL_COMBINE_ALPHA), GL_MODULATE,
            "glspec21 2.5 (a command that generates an error has no effect)");
    }
    for (GLenum pname : {GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA}) {
        gl.TexEnvi(GL_TEXTURE_ENV, pname, GL_SRC_COLOR);
        rules.expectError(GL_INVALID_ENUM,
                          fmt::format("TexEnvi({}, SRC_COLOR)", dot3::tokenName(pname)),
                          "ARB_texture_env_combine, Errors (OPERANDn_ALPHA takes SRC_ALPHA or "
                          "ONE_MINUS_SRC_ALPHA)");
    }
    return rules.verdict(
        "COMBINE_ALPHA rejects the DOT3 tokens and OPERANDn_ALPHA rejects "
        "SRC_COLOR with INVALID_ENUM");
}

}  // namespace

void addDot3State(Registry& r) {
    r.add({"dot3.state.initial_values",
           "Every COMBINE parameter starts at the value of the spec's state table",
           dot3::combineDot3Requirements()},
          initialState);
    r.add({"dot3.state.round_trip",
           "Every COMBINE parameter and TEXTURE_ENV_COLOR reads back what was set, per unit",
           dot3::combineDot3Requirements()},
          roundTrip);
    r.add({"dot3.errors.combine_alpha_rejects_dot3",
           "DOT3 tokens for COMBINE_ALPHA and SRC_COLOR for OPERANDn_ALPHA give INVALID_ENUM",
           dot3::combineDot3Requirements()},
          alphaRejectsDot3);
}

}  // namespace glassay::cases
