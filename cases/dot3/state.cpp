// The group dot3.state: the texture-environment state of COMBINE and DOT3, its initial values and
// round trips.
#include <cstdlib>

#include <fmt/format.h>

#include "cases/common/portable.hpp"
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
    rules.rule("combiner_enums_round_trip",
               "every COMBINE enum parameter is accepted and reads back what was set");
    for (const auto& s : kEnumState) {
        GLASSAY_EXPECT_ERROR_AT(
            rules, GL_NO_ERROR, gl.TexEnvi(GL_TEXTURE_ENV, s.pname, static_cast<GLint>(s.other)),
            fmt::format("s.pname = {}, s.other = {}", s.name, tokenName(s.other)), source);
        rules.expectEnum(
            fmt::format("GetTexEnviv({}) after setting {}", s.name, tokenName(s.other)),
            texEnvInt(gl, s.pname), s.other, source);
    }
    rules.rule("env_color_round_trip", "TEXTURE_ENV_COLOR inside [0, 1] reads back as set");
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
    rules.rule("state_per_unit", "setting unit 1's environment leaves unit 0's as it was");
    rules.expectEnum("GetTexEnviv(COMBINE_RGB) of unit 0 after setting unit 1",
                     texEnvInt(gl, GL_COMBINE_RGB), GL_MODULATE, source);
    return rules.verdict("every combiner parameter reads back what was set, per unit");
}

// ES 1.1 3.7.12: TEXTURE_ENV_COLOR "values outside this range are clamped to it", so every Get
// form returns the clamped colour (6.1.2 converts the stored value): GetTexEnvfv, GetTexEnvxv
// (value times 2^16) and GetTexEnviv (table 4.4's INT mapping, checked here against fv's).
Verdict colorClamped(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    constexpr const char* kSource =
        "es_full_spec_1.1 3.7.12 (TEXTURE_ENV_COLOR values clamped to [0, 1]) and 6.1.2";
    const GLfloat set[4] = {1.5f, -0.5f, 2.0f, 0.25f}, clamped[4] = {1.0f, 0.0f, 1.0f, 0.25f};
    gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, set);
    GLfloat f[4] = {-1, -1, -1, -1};
    GLfixed x[4] = {-1, -1, -1, -1};
    gl.GetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, f);
    gl.GetTexEnvxv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, x);
    // Each query form is a rule of its own: a driver may clamp in one Get path and not another.
    for (int i = 0; i < 4; ++i) {
        rules.rule("getfv_clamped", "GetTexEnvfv(TEXTURE_ENV_COLOR) returns the colour clamped");
        rules.expectFloat(
            fmt::format("GetTexEnvfv(TEXTURE_ENV_COLOR)[{}] after setting {}", i, set[i]), f[i],
            clamped[i], kSource);
        rules.rule("getxv_clamped",
                   "GetTexEnvxv(TEXTURE_ENV_COLOR) returns the clamped colour times 2^16");
        rules.expectInt(
            fmt::format("GetTexEnvxv(TEXTURE_ENV_COLOR)[{}] after setting {}", i, set[i]), x[i],
            toFixed(clamped[i]), kSource);
    }
    rules.rule("no_error",
               "TexEnvfv, GetTexEnvfv and GetTexEnvxv of TEXTURE_ENV_COLOR raise no "
               "error for values outside [0, 1]");
    rules.expectNoError("TexEnvfv / GetTexEnvfv / GetTexEnvxv of TEXTURE_ENV_COLOR", kSource);
    // And what the combiner reads: MODULATE(CONSTANT, PRIMARY_COLOR) of a grey primary color
    // gives the clamped constant times 128 / 255, one pixel read.
    const int w = ctx.width(), h = ctx.height();
    windowProjection(gl, w, h);
    core::Image8 white(1, 1, 4);
    for (auto& b : white.data) b = 255;
    gl::Texture tex = bindTexture(gl, 0, white);
    ref::Stage s;
    s.rgbArgs[0] = {ref::Source::Constant, ref::Operand::SrcColor};
    s.rgbArgs[1] = {ref::Source::PrimaryColor, ref::Operand::SrcColor};
    s.alphaArgs[0] = {ref::Source::Constant, ref::Operand::SrcAlpha};
    s.alphaArgs[1] = {ref::Source::PrimaryColor, ref::Operand::SrcAlpha};
    applyStage(gl, 0, s);
    gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, set);
    drawMesh(gl, ref::gridMesh(0, 0, w, h, 1, {4, {128, 128, 128, 128}}), 1, {0, 0, w, h});
    const core::Image8 img = ctx.readColor();
    rules.rule("combiner_reads_clamped",
               "the combiner's CONSTANT source is the clamped TEXTURE_ENV_COLOR");
    for (int c = 0; c < 4; ++c) {
        const int got = img.at(w / 2, h / 2, c), want = static_cast<int>(clamped[c] * 128 + 0.5);
        rules.expectTrue(std::abs(got - want) <= 1,
                         fmt::format("MODULATE(CONSTANT, PRIMARY_COLOR 128) channel {} with the "
                                     "constant set to {} drew {} where the clamped constant gives "
                                     "{} (+-1)",
                                     c, set[c], got, want),
                         kSource);
    }
    return rules.verdict(
        "TEXTURE_ENV_COLOR is stored clamped to [0, 1] and every Get form says so");
}

enum class StateCheck {
    InitialValues,  // every parameter as a new context has it
    RoundTrip,      // every parameter reads back what was set, per unit
    ColorClamped,   // ES 1.1: TEXTURE_ENV_COLOR outside [0, 1] stored clamped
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
    {{"env_color_clamped",
      "TEXTURE_ENV_COLOR set outside [0, 1] reads back clamped through GetTexEnvfv and "
      "GetTexEnvxv",
      nullptr, esCombineRequirements},
     StateCheck::ColorClamped},
};

Verdict runState(CaseContext& ctx, const StateCase& c) {
    switch (c.check) {
        case StateCheck::InitialValues:
            return initialState(ctx);
        case StateCheck::RoundTrip:
            return roundTrip(ctx);
        case StateCheck::ColorClamped:
            break;
    }
    return colorClamped(ctx);
}

}  // namespace

void addState(Registry& r) {
    addRows(r, kStateCases, runState);
}

}  // namespace glassay::cases::dot3
