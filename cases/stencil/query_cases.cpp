// Stencil commands reject enums they do not accept and leave their state alone when they do
// (glspec21 2.5: INVALID_ENUM, the command is ignored), and state queries return what was set,
// ref clamped (glspec21 4.1.5, tables 6.20 and 6.21; EXT_stencil_two_side; ATI_separate_stencil).
#include "cases/common/rules.hpp"
#include "cases/stencil/state_queries.hpp"
#include "cases/stencil/volume_cases.hpp"

namespace glassay::cases {

namespace {

constexpr const char* kErrors = "glspec21 2.5 (INVALID_ENUM; the offending command is ignored)";
constexpr GLenum kNotAnEnum = 0x1234;

using stencil::integer;

Verdict invalidEnums(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    gl.StencilFunc(GL_LEQUAL, 7, 0x3C);
    gl.StencilOp(GL_INCR, GL_DECR, GL_INVERT);
    rules.expectNoError("StencilFunc(LEQUAL, 7, 0x3c); StencilOp(INCR, DECR, INVERT)",
                        "glspec21 4.1.5");
    gl.StencilFunc(GL_INVERT, 0, 0xFF);
    rules.expectError(GL_INVALID_ENUM, "StencilFunc(INVERT, 0, 0xff)", kErrors);
    gl.StencilFunc(GL_ALWAYS + 1, 0, 0xFF);
    rules.expectError(GL_INVALID_ENUM, "StencilFunc(ALWAYS + 1, 0, 0xff)", kErrors);
    gl.StencilOp(GL_NEVER, GL_KEEP, GL_KEEP);
    rules.expectError(GL_INVALID_ENUM, "StencilOp(NEVER, KEEP, KEEP) (bad sfail)", kErrors);
    gl.StencilOp(GL_KEEP, GL_ONE, GL_KEEP);
    rules.expectError(GL_INVALID_ENUM, "StencilOp(KEEP, ONE, KEEP) (bad dpfail)", kErrors);
    gl.StencilOp(GL_KEEP, GL_KEEP, kNotAnEnum);
    rules.expectError(GL_INVALID_ENUM, "StencilOp(KEEP, KEEP, 0x1234) (bad dppass)", kErrors);
    rules.expectEnum("GetIntegerv(STENCIL_FUNC) after the rejected calls",
                     integer(gl, GL_STENCIL_FUNC), GL_LEQUAL, kErrors);
    rules.expectInt("GetIntegerv(STENCIL_REF) after the rejected calls",
                    integer(gl, GL_STENCIL_REF), 7, kErrors);
    stencil::expectOps(rules, gl, "after the rejected calls", GL_INCR, GL_DECR, GL_INVERT, kErrors);
    return rules.verdict("StencilFunc and StencilOp reject bad enums and keep their state");
}

Verdict invalidEnumsGl20(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    gl.StencilOpSeparate(GL_FRONT_LEFT, GL_INCR, GL_INCR, GL_INCR);
    rules.expectError(GL_INVALID_ENUM, "StencilOpSeparate(FRONT_LEFT, ...) (bad face)", kErrors);
    gl.StencilOpSeparate(GL_BACK, GL_KEEP, kNotAnEnum, GL_KEEP);
    rules.expectError(GL_INVALID_ENUM, "StencilOpSeparate(BACK, KEEP, 0x1234, KEEP)", kErrors);
    gl.StencilFuncSeparate(GL_KEEP, GL_LESS, 1, 0xFF);
    rules.expectError(GL_INVALID_ENUM, "StencilFuncSeparate(KEEP, LESS, ...) (bad face)", kErrors);
    gl.StencilFuncSeparate(GL_BACK, GL_REPLACE, 1, 0xFF);
    rules.expectError(GL_INVALID_ENUM, "StencilFuncSeparate(BACK, REPLACE, ...) (bad func)",
                      kErrors);
    gl.StencilMaskSeparate(GL_FRONT_LEFT, 0);
    rules.expectError(GL_INVALID_ENUM, "StencilMaskSeparate(FRONT_LEFT, 0) (bad face)", kErrors);
    rules.expectEnum("GetIntegerv(STENCIL_BACK_PASS_DEPTH_FAIL) after the rejected calls",
                     integer(gl, GL_STENCIL_BACK_PASS_DEPTH_FAIL), GL_KEEP, kErrors);
    rules.expectEnum("GetIntegerv(STENCIL_FAIL) after the rejected calls",
                     integer(gl, GL_STENCIL_FAIL), GL_KEEP, kErrors);
    rules.expectEnum("GetIntegerv(STENCIL_BACK_FUNC) after the rejected calls",
                     integer(gl, GL_STENCIL_BACK_FUNC), GL_ALWAYS, kErrors);
    rules.expectInt("GetIntegerv(STENCIL_BACK_REF) after the rejected calls",
                    integer(gl, GL_STENCIL_BACK_REF), 0, kErrors);
    rules.expectTrue((integer(gl, GL_STENCIL_WRITEMASK) & 0xFF) == 0xFF,
                     "STENCIL_WRITEMASK changed by a rejected StencilMaskSeparate", kErrors);
    return rules.verdict(
        "StencilOpSeparate, StencilFuncSeparate and StencilMaskSeparate reject "
        "bad faces and enums and keep their state");
}

Verdict invalidEnumsExt(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    constexpr const char* kSource = "EXT_stencil_two_side (face is FRONT or BACK); glspec21 2.5";
    gl.ActiveStencilFaceEXT(GL_FRONT_AND_BACK);
    rules.expectError(GL_INVALID_ENUM, "ActiveStencilFaceEXT(FRONT_AND_BACK)", kSource);
    gl.ActiveStencilFaceEXT(GL_BACK);
    gl.ActiveStencilFaceEXT(GL_KEEP);
    rules.expectError(GL_INVALID_ENUM, "ActiveStencilFaceEXT(KEEP)", kSource);
    rules.expectEnum("GetIntegerv(ACTIVE_STENCIL_FACE_EXT) after a rejected call",
                     integer(gl, GL_ACTIVE_STENCIL_FACE_EXT), GL_BACK, kSource);
    gl.ActiveStencilFaceEXT(GL_FRONT);
    return rules.verdict("ActiveStencilFaceEXT rejects faces other than FRONT and BACK");
}

Verdict invalidEnumsAti(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    constexpr const char* kSource = "ATI_separate_stencil (accepted tokens); glspec21 2.5";
    gl.StencilOpSeparateATI(GL_FRONT_LEFT, GL_INCR, GL_INCR, GL_INCR);
    rules.expectError(GL_INVALID_ENUM, "StencilOpSeparateATI(FRONT_LEFT, ...) (bad face)", kSource);
    gl.StencilOpSeparateATI(GL_FRONT, kNotAnEnum, GL_KEEP, GL_KEEP);
    rules.expectError(GL_INVALID_ENUM, "StencilOpSeparateATI(FRONT, 0x1234, KEEP, KEEP)", kSource);
    gl.StencilFuncSeparateATI(GL_KEEP, GL_ALWAYS, 0, 0xFF);
    rules.expectError(GL_INVALID_ENUM, "StencilFuncSeparateATI(KEEP, ALWAYS, ...) (bad frontfunc)",
                      kSource);
    gl.StencilFuncSeparateATI(GL_ALWAYS, GL_INVERT, 0, 0xFF);
    rules.expectError(GL_INVALID_ENUM, "StencilFuncSeparateATI(ALWAYS, INVERT, ...) (bad backfunc)",
                      kSource);
    rules.expectEnum("GetIntegerv(STENCIL_FAIL) after the rejected calls",
                     integer(gl, GL_STENCIL_FAIL), GL_KEEP, kSource);
    rules.expectEnum("GetIntegerv(STENCIL_BACK_FUNC_ATI) after the rejected calls",
                     integer(gl, GL_STENCIL_BACK_FUNC_ATI), GL_ALWAYS, kSource);
    return rules.verdict("StencilOpSeparateATI and StencilFuncSeparateATI reject bad enums");
}

// The s low bits of a mask that the spec initialises to all ones; how wider bits convert to a
// GLint is not fixed, so only those are checked.
bool lowBitsAllOnes(GLint v) {
    return (v & 0xFF) == 0xFF;
}

Verdict stateQueries(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    constexpr const char* kSource = "glspec21 4.1.5, table 6.20 (initial state)";
    constexpr const char* kClamp =
        "glspec21 4.1.5 (ref is clamped to [0, 2^s - 1]; GL 3.0 and later: queries of ref clamp)";
    rules.expectTrue(gl.IsEnabled(GL_STENCIL_TEST) == GL_FALSE, "STENCIL_TEST enabled initially",
                     kSource);
    rules.expectEnum("GetIntegerv(STENCIL_FUNC) initially", integer(gl, GL_STENCIL_FUNC), GL_ALWAYS,
                     kSource);
    rules.expectInt("GetIntegerv(STENCIL_REF) initially", integer(gl, GL_STENCIL_REF), 0, kSource);
    rules.expectTrue(lowBitsAllOnes(integer(gl, GL_STENCIL_VALUE_MASK)),
                     "STENCIL_VALUE_MASK is all ones initially", kSource);
    rules.expectTrue(lowBitsAllOnes(integer(gl, GL_STENCIL_WRITEMASK)),
                     "STENCIL_WRITEMASK is all ones initially", "glspec21 table 6.21");
    stencil::expectOps(rules, gl, "initially", GL_KEEP, GL_KEEP, GL_KEEP, kSource);
    gl.StencilFunc(GL_GREATER, 0x5A, 0x3C);
    // Not ZERO: its value 0 would print as GL_NO_ERROR in a message.
    gl.StencilOp(GL_INVERT, GL_REPLACE, GL_DECR);
    gl.StencilMask(0xA5);
    rules.expectNoError(
        "StencilFunc(GREATER, 0x5a, 0x3c); StencilOp(INVERT, REPLACE, DECR); "
        "StencilMask(0xa5)",
        "glspec21 4.1.5");
    rules.expectEnum("GetIntegerv(STENCIL_FUNC)", integer(gl, GL_STENCIL_FUNC), GL_GREATER,
                     "glspec21 table 6.20");
    rules.expectInt("GetIntegerv(STENCIL_REF)", integer(gl, GL_STENCIL_REF), 0x5A,
                    "glspec21 table 6.20");
    rules.expectInt("GetIntegerv(STENCIL_VALUE_MASK)", integer(gl, GL_STENCIL_VALUE_MASK), 0x3C,
                    "glspec21 table 6.20");
    stencil::expectOps(rules, gl, "", GL_INVERT, GL_REPLACE, GL_DECR, "glspec21 table 6.20");
    rules.expectInt("GetIntegerv(STENCIL_WRITEMASK)", integer(gl, GL_STENCIL_WRITEMASK), 0xA5,
                    "glspec21 table 6.21");
    gl.StencilFunc(GL_LESS, 300, 0xFF);
    rules.expectInt("GetIntegerv(STENCIL_REF) after StencilFunc(LESS, 300, 0xff)",
                    integer(gl, GL_STENCIL_REF), 255, kClamp);
    gl.StencilFunc(GL_LESS, -5, 0xFF);
    rules.expectInt("GetIntegerv(STENCIL_REF) after StencilFunc(LESS, -5, 0xff)",
                    integer(gl, GL_STENCIL_REF), 0, kClamp);
    return rules.verdict(
        "stencil state queries return the initial values, what was set, and "
        "the clamped reference");
}

Verdict backStateQueries(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    constexpr const char* kSource = "glspec21 4.1.5, tables 6.20 and 6.21 (back stencil state)";
    rules.expectInt("GetIntegerv(STENCIL_BACK_REF) initially", integer(gl, GL_STENCIL_BACK_REF), 0,
                    kSource);
    rules.expectTrue(lowBitsAllOnes(integer(gl, GL_STENCIL_BACK_VALUE_MASK)),
                     "STENCIL_BACK_VALUE_MASK is all ones initially", kSource);
    rules.expectTrue(lowBitsAllOnes(integer(gl, GL_STENCIL_BACK_WRITEMASK)),
                     "STENCIL_BACK_WRITEMASK is all ones initially", kSource);
    gl.StencilFuncSeparate(GL_BACK, GL_NOTEQUAL, 0x21, 0x0F);
    gl.StencilMaskSeparate(GL_BACK, 0x3C);
    rules.expectNoError(
        "StencilFuncSeparate(BACK, NOTEQUAL, 0x21, 0x0f); "
        "StencilMaskSeparate(BACK, 0x3c)",
        kSource);
    rules.expectInt("GetIntegerv(STENCIL_BACK_REF)", integer(gl, GL_STENCIL_BACK_REF), 0x21,
                    kSource);
    rules.expectInt("GetIntegerv(STENCIL_BACK_VALUE_MASK)", integer(gl, GL_STENCIL_BACK_VALUE_MASK),
                    0x0F, kSource);
    rules.expectInt("GetIntegerv(STENCIL_BACK_WRITEMASK)", integer(gl, GL_STENCIL_BACK_WRITEMASK),
                    0x3C, kSource);
    rules.expectInt("GetIntegerv(STENCIL_REF) of the untouched front", integer(gl, GL_STENCIL_REF),
                    0, kSource);
    rules.expectTrue(lowBitsAllOnes(integer(gl, GL_STENCIL_WRITEMASK)),
                     "STENCIL_WRITEMASK of the untouched front is all ones", kSource);
    gl.StencilFuncSeparate(GL_BACK, GL_NOTEQUAL, 1000, 0x0F);
    rules.expectInt("GetIntegerv(STENCIL_BACK_REF) after StencilFuncSeparate(BACK, ..., 1000, ...)",
                    integer(gl, GL_STENCIL_BACK_REF), 255, "glspec21 4.1.5 (ref clamped)");
    // StencilFunc and StencilMask set both faces.
    gl.StencilFunc(GL_EQUAL, 0x44, 0x77);
    gl.StencilMask(0x11);
    rules.expectEnum("GetIntegerv(STENCIL_BACK_FUNC) after StencilFunc(EQUAL, ...)",
                     integer(gl, GL_STENCIL_BACK_FUNC), GL_EQUAL,
                     "glspec21 4.1.5 (StencilFunc sets front and back)");
    rules.expectInt("GetIntegerv(STENCIL_BACK_REF) after StencilFunc(EQUAL, 0x44, 0x77)",
                    integer(gl, GL_STENCIL_BACK_REF), 0x44,
                    "glspec21 4.1.5 (StencilFunc sets front and back)");
    rules.expectInt("GetIntegerv(STENCIL_BACK_VALUE_MASK) after StencilFunc(EQUAL, 0x44, 0x77)",
                    integer(gl, GL_STENCIL_BACK_VALUE_MASK), 0x77,
                    "glspec21 4.1.5 (StencilFunc sets front and back)");
    rules.expectInt("GetIntegerv(STENCIL_BACK_WRITEMASK) after StencilMask(0x11)",
                    integer(gl, GL_STENCIL_BACK_WRITEMASK), 0x11,
                    "glspec21 4.2.2 (StencilMask sets front and back)");
    return rules.verdict(
        "back stencil ref, value mask and write mask queries return what was "
        "set, apart from the front");
}

Verdict twoSideMaskQueries(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    constexpr const char* kSource =
        "EXT_stencil_two_side 4.1.5 (queries return the active face's state)";
    gl.ActiveStencilFaceEXT(GL_BACK);
    gl.StencilFunc(GL_GEQUAL, 300, 0x3C);
    gl.StencilMask(0x0F);
    rules.expectNoError(
        "ActiveStencilFaceEXT(BACK); StencilFunc(GEQUAL, 300, 0x3c); "
        "StencilMask(0x0f)",
        kSource);
    rules.expectInt("GetIntegerv(STENCIL_REF) with the back face active (300 clamped)",
                    integer(gl, GL_STENCIL_REF), 255, kSource);
    rules.expectInt("GetIntegerv(STENCIL_VALUE_MASK) with the back face active",
                    integer(gl, GL_STENCIL_VALUE_MASK), 0x3C, kSource);
    rules.expectInt("GetIntegerv(STENCIL_WRITEMASK) with the back face active",
                    integer(gl, GL_STENCIL_WRITEMASK), 0x0F, kSource);
    gl.ActiveStencilFaceEXT(GL_FRONT);
    rules.expectInt("GetIntegerv(STENCIL_REF) of the front face", integer(gl, GL_STENCIL_REF), 0,
                    kSource);
    rules.expectTrue(lowBitsAllOnes(integer(gl, GL_STENCIL_VALUE_MASK)),
                     "STENCIL_VALUE_MASK of the front face is all ones", kSource);
    rules.expectTrue(lowBitsAllOnes(integer(gl, GL_STENCIL_WRITEMASK)),
                     "STENCIL_WRITEMASK of the front face is all ones", kSource);
    return rules.verdict(
        "EXT_stencil_two_side ref, value mask and write mask queries follow the "
        "active face");
}

}  // namespace

void addStencilQueries(Registry& r) {
    r.add({"stencil.limits.invalid_enums",
           "StencilFunc and StencilOp give INVALID_ENUM for bad enums and keep their state",
           {}},
          invalidEnums);
    r.add({"stencil.limits.invalid_enums_gl20",
           "StencilOpSeparate, StencilFuncSeparate and StencilMaskSeparate reject bad enums",
           {{{2, 0}, {}}}},
          invalidEnumsGl20);
    r.add({"stencil.limits.invalid_enums_ext",
           "ActiveStencilFaceEXT gives INVALID_ENUM for faces other than FRONT and BACK",
           {{{1, 0}, {"GL_EXT_stencil_two_side"}}}},
          invalidEnumsExt);
    r.add({"stencil.limits.invalid_enums_ati",
           "StencilOpSeparateATI and StencilFuncSeparateATI give INVALID_ENUM for bad enums",
           {{{1, 0}, {"GL_ATI_separate_stencil"}}}},
          invalidEnumsAti);
    r.add({"stencil.limits.state_queries",
           "Stencil state queries: initial values, what was set, ref clamped",
           {}},
          stateQueries);
    r.add({"stencil.limits.back_state_queries",
           "Back-face ref, value mask and write mask queries (GL 2.0)",
           {{{2, 0}, {}}}},
          backStateQueries);
    r.add({"stencil.limits.two_side_mask_queries",
           "EXT_stencil_two_side: ref, value mask and write mask queries follow the active face",
           {{{1, 0}, {"GL_EXT_stencil_two_side"}}}},
          twoSideMaskQueries);
}

}  // namespace glassay::cases
