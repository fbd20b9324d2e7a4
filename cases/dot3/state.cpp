// The group dot3.state: the texture-environment state of COMBINE and DOT3, its initial values and
// round trips.
#include <fmt/format.h>

#include "cases/common/rules.hpp"
#include "cases/dot3/combine_gl.hpp"
#include "cases/dot3/requirements.hpp"
#include "cases/dot3/rows.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::dot3 {

namespace {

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
constexpr const char* kDesktopStateSource =
    "glspec21 3.8.13 and table 6.2x; ARB_texture_env_combine, New State";
// ES 1.1 states the same initial values (3.7.12, last paragraph) and queries (table 6.15).
constexpr const char* kEsStateSource = "es_full_spec_1.1 3.7.12 and table 6.15";
const char* stateSource(const CaseContext& ctx) {
    return ctx.es() ? kEsStateSource : kDesktopStateSource;
}

Verdict initialState(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    const char* source = stateSource(ctx);
    Rules rules(gl);
    for (const auto& s : kEnumState)
        rules.expectEnum(fmt::format("GetTexEnviv({}) in a new context", s.name),
                         texEnvInt(gl, s.pname), s.initial, source);
    for (GLenum pname : {GL_RGB_SCALE, GL_ALPHA_SCALE}) {
        GLfloat v = -1;
        gl.GetTexEnvfv(GL_TEXTURE_ENV, pname, &v);
        rules.expectFloat(fmt::format("GetTexEnvfv({}) in a new context", tokenName(pname)), v,
                          1.0f, source);
    }
    rules.expectNoError("GetTexEnviv / GetTexEnvfv of the combiner state", source);
    return rules.verdict("every combiner parameter starts at its initial value");
}

Verdict roundTrip(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    const char* source = stateSource(ctx);
    Rules rules(gl);
    gl.ActiveTexture(GL_TEXTURE1);
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    for (const auto& s : kEnumState) {
        GLASSAY_EXPECT_ERROR_AT(
            rules, GL_NO_ERROR, gl.TexEnvi(GL_TEXTURE_ENV, s.pname, static_cast<GLint>(s.other)),
            fmt::format("s.pname = {}, s.other = {}", s.name, tokenName(s.other)), source);
        rules.expectEnum(
            fmt::format("GetTexEnviv({}) after setting {}", s.name, tokenName(s.other)),
            texEnvInt(gl, s.pname), s.other, source);
    }
    const GLfloat color[4] = {0.25f, 0.5f, 0.75f, 1.0f};
    gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color);
    GLfloat got[4] = {-1, -1, -1, -1};
    gl.GetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, got);
    for (int i = 0; i < 4; ++i)
        rules.expectFloat(fmt::format("GetTexEnvfv(TEXTURE_ENV_COLOR)[{}]", i), got[i], color[i],
                          source);
    // Unit 0 keeps its own environment (the state is per texture unit, "2* x" in the state
    // tables: glspec21 6.2x, es_full_spec_1.1 6.15).
    gl.ActiveTexture(GL_TEXTURE0);
    rules.expectEnum("GetTexEnviv(COMBINE_RGB) of unit 0 after setting unit 1",
                     texEnvInt(gl, GL_COMBINE_RGB), GL_MODULATE, source);
    return rules.verdict("every combiner parameter reads back what was set, per unit");
}

enum class StateCheck {
    InitialValues,  // every parameter as a new context has it
    RoundTrip,      // every parameter reads back what was set, per unit
};

struct StateCase : GroupRow<StateCase> {
    static constexpr const char* kGroup = "state";
    StateCheck check;
};

constexpr StateCase kStateCases[] = {
    {{"initial_values", "Every COMBINE parameter starts at the value of the spec's state table",
      combineDot3Requirements, esCombineRequirements},
     StateCheck::InitialValues},
    {{"round_trip",
      "Every COMBINE parameter and TEXTURE_ENV_COLOR reads back what was set, per unit",
      combineDot3Requirements, esCombineRequirements},
     StateCheck::RoundTrip},
};

Verdict runState(CaseContext& ctx, const StateCase& c) {
    return c.check == StateCheck::InitialValues ? initialState(ctx) : roundTrip(ctx);
}

}  // namespace

void addState(Registry& r) {
    addRows(r, kStateCases, runState);
}

}  // namespace glassay::cases::dot3
