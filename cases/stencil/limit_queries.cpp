// Stencil commands reject enums they do not accept and leave their state alone when they do
// (glspec21 2.5: INVALID_ENUM, the command is ignored), and state queries return what was set,
// ref clamped (glspec21 4.1.5, tables 6.20 and 6.21; EXT_stencil_two_side; ATI_separate_stencil).
// Registered as stencil.limits.* from limits.cpp.
#include "cases/stencil/limit_queries.hpp"

#include <string>

#include <fmt/format.h>

#include "cases/common/rules.hpp"
#include "cases/stencil/citations.hpp"
#include "cases/stencil/state_queries.hpp"

namespace glassay::cases::stencil {

namespace {

constexpr const char* kErrors = "glspec21 2.5 (INVALID_ENUM; the offending command is ignored)";
constexpr GLenum kNotAnEnum = 0x1234;

// The s low bits of a mask that the spec initialises to all ones; how wider bits convert to a
// GLint is not fixed, so only those are checked.
void expectAllOnes(Rules& rules, const gl::Api& gl, GLenum mask, const char* what,
                   std::string_view source) {
    rules.expectTrue((integer(gl, mask) & 0xFF) == 0xFF, what, source);
}

// One face's reference and masks as a fresh context has them: ref 0, both masks all ones. Each
// query is named as the message gives it.
struct FreshFace {
    const char* refQuery;
    GLenum ref;
    const char* valueMaskIsAllOnes;
    GLenum valueMask;
    const char* writeMaskIsAllOnes;
    GLenum writeMask;
};
void expectFresh(Rules& rules, const gl::Api& gl, const FreshFace& f, const char* source) {
    rules.expectInt(f.refQuery, integer(gl, f.ref), 0, source);
    expectAllOnes(rules, gl, f.valueMask, f.valueMaskIsAllOnes, source);
    expectAllOnes(rules, gl, f.writeMask, f.writeMaskIsAllOnes, source);
}

}  // namespace

void invalidEnums(const gl::Api& gl, Rules& rules) {
    const std::string kErrors = citedOn(gl.client, stencil::kErrors),
                      kStencil = citedOn(gl.client, "glspec21 4.1.5");
    GLASSAY_EXPECT_NO_ERROR(rules, gl.StencilFunc(GL_LEQUAL, 7, 0x3C), kStencil);
    GLASSAY_EXPECT_NO_ERROR(rules, gl.StencilOp(GL_INCR, GL_DECR, GL_INVERT), kStencil);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM, gl.StencilFunc(GL_INVERT, 0, 0xFF), kErrors);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM, gl.StencilFunc(GL_ALWAYS + 1, 0, 0xFF), kErrors);
    // A bad sfail, dpfail and dppass.
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM, gl.StencilOp(GL_NEVER, GL_KEEP, GL_KEEP), kErrors);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM, gl.StencilOp(GL_KEEP, GL_ONE, GL_KEEP), kErrors);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM, gl.StencilOp(GL_KEEP, GL_KEEP, kNotAnEnum),
                         kErrors);
    constexpr ExpectedState kKept[] = {{"STENCIL_FUNC", GL_STENCIL_FUNC, GL_LEQUAL},
                                       expectedInt("STENCIL_REF", GL_STENCIL_REF, 7)};
    expectState(rules, gl, kKept, "after the rejected calls", kErrors);
    stencil::expectOps(rules, gl, "after the rejected calls", GL_INCR, GL_DECR, GL_INVERT, kErrors);
}

void invalidEnumsGl20(const gl::Api& gl, Rules& rules) {
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM,
                         gl.StencilOpSeparate(GL_FRONT_LEFT, GL_INCR, GL_INCR, GL_INCR), kErrors);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM,
                         gl.StencilOpSeparate(GL_BACK, GL_KEEP, kNotAnEnum, GL_KEEP), kErrors);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM, gl.StencilFuncSeparate(GL_KEEP, GL_LESS, 1, 0xFF),
                         kErrors);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM,
                         gl.StencilFuncSeparate(GL_BACK, GL_REPLACE, 1, 0xFF), kErrors);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM, gl.StencilMaskSeparate(GL_FRONT_LEFT, 0), kErrors);
    constexpr ExpectedState kKept[] = {
        {"STENCIL_BACK_PASS_DEPTH_FAIL", GL_STENCIL_BACK_PASS_DEPTH_FAIL, GL_KEEP},
        {"STENCIL_FAIL", GL_STENCIL_FAIL, GL_KEEP},
        {"STENCIL_BACK_FUNC", GL_STENCIL_BACK_FUNC, GL_ALWAYS},
        expectedInt("STENCIL_BACK_REF", GL_STENCIL_BACK_REF, 0)};
    expectState(rules, gl, kKept, "after the rejected calls", kErrors);
    expectAllOnes(rules, gl, GL_STENCIL_WRITEMASK,
                  "STENCIL_WRITEMASK changed by a rejected StencilMaskSeparate", kErrors);
}

void invalidEnumsExt(const gl::Api& gl, Rules& rules) {
    constexpr const char* kSource = "EXT_stencil_two_side (face is FRONT or BACK); glspec21 2.5";
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM, gl.ActiveStencilFaceEXT(GL_FRONT_AND_BACK),
                         kSource);
    gl.ActiveStencilFaceEXT(GL_BACK);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM, gl.ActiveStencilFaceEXT(GL_KEEP), kSource);
    rules.expectEnum("GetIntegerv(ACTIVE_STENCIL_FACE_EXT) after a rejected call",
                     integer(gl, GL_ACTIVE_STENCIL_FACE_EXT), GL_BACK, kSource);
    gl.ActiveStencilFaceEXT(GL_FRONT);
}

void invalidEnumsAti(const gl::Api& gl, Rules& rules) {
    constexpr const char* kSource = "ATI_separate_stencil (accepted tokens); glspec21 2.5";
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM,
                         gl.StencilOpSeparateATI(GL_FRONT_LEFT, GL_INCR, GL_INCR, GL_INCR),
                         kSource);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM,
                         gl.StencilOpSeparateATI(GL_FRONT, kNotAnEnum, GL_KEEP, GL_KEEP), kSource);
    // A bad front function, then a bad back function.
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM,
                         gl.StencilFuncSeparateATI(GL_KEEP, GL_ALWAYS, 0, 0xFF), kSource);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM,
                         gl.StencilFuncSeparateATI(GL_ALWAYS, GL_INVERT, 0, 0xFF), kSource);
    constexpr ExpectedState kKept[] = {
        {"STENCIL_FAIL", GL_STENCIL_FAIL, GL_KEEP},
        {"STENCIL_BACK_FUNC_ATI", GL_STENCIL_BACK_FUNC_ATI, GL_ALWAYS}};
    expectState(rules, gl, kKept, "after the rejected calls", kSource);
}

namespace {

// What GetIntegerv(STENCIL_REF) returns after references outside [0, 255]. glspec21 onwards
// clamps it (GL 3.0 and later say so of the query); es_full_spec_1.1 4.1.5 clamps the reference
// the test uses but keeps "the most recent values passed to StencilFunc" as the state, so on
// ES 1.1 the value passed is allowed too.
void refQueries(const gl::Api& gl, Rules& rules) {
    if (!gl.es()) {
        constexpr const char* kClamp =
            "glspec21 4.1.5 (ref is clamped to [0, 2^s - 1]; GL 3.0 and later: queries of ref "
            "clamp)";
        gl.StencilFunc(GL_LESS, 300, 0xFF);
        rules.expectInt("GetIntegerv(STENCIL_REF) after StencilFunc(LESS, 300, 0xff)",
                        integer(gl, GL_STENCIL_REF), 255, kClamp);
        gl.StencilFunc(GL_LESS, -5, 0xFF);
        rules.expectInt("GetIntegerv(STENCIL_REF) after StencilFunc(LESS, -5, 0xff)",
                        integer(gl, GL_STENCIL_REF), 0, kClamp);
        return;
    }
    constexpr const char* kEs =
        "es_full_spec_1.1 4.1.5 (ref is clamped to [0, 2^s - 1]; the state is the most recent "
        "values passed to StencilFunc) and table 6.16";
    for (GLint ref : {300, -5}) {
        gl.StencilFunc(GL_LESS, ref, 0xFF);
        const GLint got = integer(gl, GL_STENCIL_REF);
        rules.expectTrue(got == ref || got == (ref < 0 ? 0 : 255),
                         fmt::format("GetIntegerv(STENCIL_REF) after StencilFunc(LESS, {}, 0xff) "
                                     "is {}, neither the value passed nor it clamped",
                                     ref, got),
                         kEs);
    }
}

}  // namespace

void stateQueries(const gl::Api& gl, Rules& rules) {
    const std::string kSource = gl.es() ? "es_full_spec_1.1 4.1.5, table 6.16 (initial state)"
                                        : "glspec21 4.1.5, table 6.20 (initial state)";
    const std::string kStencil = citedOn(gl.client, "glspec21 4.1.5"),
                      kTable620 = citedOn(gl.client, "glspec21 table 6.20"),
                      kTable621 = citedOn(gl.client, "glspec21 table 6.21");
    rules.expectTrue(gl.IsEnabled(GL_STENCIL_TEST) == GL_FALSE, "STENCIL_TEST enabled initially",
                     kSource);
    constexpr ExpectedState kInitial[] = {{"STENCIL_FUNC", GL_STENCIL_FUNC, GL_ALWAYS},
                                          expectedInt("STENCIL_REF", GL_STENCIL_REF, 0)};
    expectState(rules, gl, kInitial, "initially", kSource);
    expectAllOnes(rules, gl, GL_STENCIL_VALUE_MASK, "STENCIL_VALUE_MASK is all ones initially",
                  kSource);
    expectAllOnes(rules, gl, GL_STENCIL_WRITEMASK, "STENCIL_WRITEMASK is all ones initially",
                  kTable621);
    stencil::expectOps(rules, gl, "initially", GL_KEEP, GL_KEEP, GL_KEEP, kSource);
    GLASSAY_EXPECT_NO_ERROR(rules, gl.StencilFunc(GL_GREATER, 0x5A, 0x3C), kStencil);
    // Not ZERO: its value 0 would print as GL_NO_ERROR in a message.
    GLASSAY_EXPECT_NO_ERROR(rules, gl.StencilOp(GL_INVERT, GL_REPLACE, GL_DECR), kStencil);
    GLASSAY_EXPECT_NO_ERROR(rules, gl.StencilMask(0xA5), kStencil);
    constexpr ExpectedState kSet[] = {
        {"STENCIL_FUNC", GL_STENCIL_FUNC, GL_GREATER},
        expectedInt("STENCIL_REF", GL_STENCIL_REF, 0x5A),
        expectedInt("STENCIL_VALUE_MASK", GL_STENCIL_VALUE_MASK, 0x3C)};
    expectState(rules, gl, kSet, "", kTable620);
    stencil::expectOps(rules, gl, "", GL_INVERT, GL_REPLACE, GL_DECR, kTable620);
    rules.expectInt("GetIntegerv(STENCIL_WRITEMASK)", integer(gl, GL_STENCIL_WRITEMASK), 0xA5,
                    kTable621);
    refQueries(gl, rules);
}

// The back face's ref and masks as set apart from the front's; then StencilFunc and StencilMask,
// which set both faces.
void backStateQueries(const gl::Api& gl, Rules& rules) {
    constexpr const char* kSource = "glspec21 4.1.5, tables 6.20 and 6.21 (back stencil state)";
    constexpr const char* kBoth = "glspec21 4.1.5 (StencilFunc sets front and back)";
    expectFresh(rules, gl,
                {"GetIntegerv(STENCIL_BACK_REF) initially", GL_STENCIL_BACK_REF,
                 "STENCIL_BACK_VALUE_MASK is all ones initially", GL_STENCIL_BACK_VALUE_MASK,
                 "STENCIL_BACK_WRITEMASK is all ones initially", GL_STENCIL_BACK_WRITEMASK},
                kSource);
    GLASSAY_EXPECT_NO_ERROR(rules, gl.StencilFuncSeparate(GL_BACK, GL_NOTEQUAL, 0x21, 0x0F),
                            kSource);
    GLASSAY_EXPECT_NO_ERROR(rules, gl.StencilMaskSeparate(GL_BACK, 0x3C), kSource);
    constexpr ExpectedState kSet[] = {
        expectedInt("STENCIL_BACK_REF", GL_STENCIL_BACK_REF, 0x21),
        expectedInt("STENCIL_BACK_VALUE_MASK", GL_STENCIL_BACK_VALUE_MASK, 0x0F),
        expectedInt("STENCIL_BACK_WRITEMASK", GL_STENCIL_BACK_WRITEMASK, 0x3C)};
    expectState(rules, gl, kSet, "", kSource);
    rules.expectInt("GetIntegerv(STENCIL_REF) of the untouched front", integer(gl, GL_STENCIL_REF),
                    0, kSource);
    expectAllOnes(rules, gl, GL_STENCIL_WRITEMASK,
                  "STENCIL_WRITEMASK of the untouched front is all ones", kSource);
    gl.StencilFuncSeparate(GL_BACK, GL_NOTEQUAL, 1000, 0x0F);
    rules.expectInt("GetIntegerv(STENCIL_BACK_REF) after StencilFuncSeparate(BACK, ..., 1000, ...)",
                    integer(gl, GL_STENCIL_BACK_REF), 255, "glspec21 4.1.5 (ref clamped)");
    gl.StencilFunc(GL_EQUAL, 0x44, 0x77);
    gl.StencilMask(0x11);
    constexpr ExpectedState kByStencilFunc[] = {
        expectedInt("STENCIL_BACK_REF", GL_STENCIL_BACK_REF, 0x44),
        expectedInt("STENCIL_BACK_VALUE_MASK", GL_STENCIL_BACK_VALUE_MASK, 0x77)};
    rules.expectEnum("GetIntegerv(STENCIL_BACK_FUNC) after StencilFunc(EQUAL, ...)",
                     integer(gl, GL_STENCIL_BACK_FUNC), GL_EQUAL, kBoth);
    expectState(rules, gl, kByStencilFunc, "after StencilFunc(EQUAL, 0x44, 0x77)", kBoth);
    rules.expectInt("GetIntegerv(STENCIL_BACK_WRITEMASK) after StencilMask(0x11)",
                    integer(gl, GL_STENCIL_BACK_WRITEMASK), 0x11,
                    "glspec21 4.2.2 (StencilMask sets front and back)");
}

void twoSideMaskQueries(const gl::Api& gl, Rules& rules) {
    constexpr const char* kSource =
        "EXT_stencil_two_side 4.1.5 (queries return the active face's state)";
    GLASSAY_EXPECT_NO_ERROR(rules, gl.ActiveStencilFaceEXT(GL_BACK), kSource);
    GLASSAY_EXPECT_NO_ERROR(rules, gl.StencilFunc(GL_GEQUAL, 300, 0x3C), kSource);
    GLASSAY_EXPECT_NO_ERROR(rules, gl.StencilMask(0x0F), kSource);
    rules.expectInt("GetIntegerv(STENCIL_REF) with the back face active (300 clamped)",
                    integer(gl, GL_STENCIL_REF), 255, kSource);
    constexpr ExpectedState kBack[] = {
        expectedInt("STENCIL_VALUE_MASK", GL_STENCIL_VALUE_MASK, 0x3C),
        expectedInt("STENCIL_WRITEMASK", GL_STENCIL_WRITEMASK, 0x0F)};
    expectState(rules, gl, kBack, "with the back face active", kSource);
    gl.ActiveStencilFaceEXT(GL_FRONT);
    expectFresh(rules, gl,
                {"GetIntegerv(STENCIL_REF) of the front face", GL_STENCIL_REF,
                 "STENCIL_VALUE_MASK of the front face is all ones", GL_STENCIL_VALUE_MASK,
                 "STENCIL_WRITEMASK of the front face is all ones", GL_STENCIL_WRITEMASK},
                kSource);
}

}  // namespace glassay::cases::stencil
