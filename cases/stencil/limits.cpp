// stencil.limits.*: the stencil state and buffers shadow volumes depend on (glspec21 4.1.5, 4.2.2,
// 4.2.3, 4.3.2; EXT_stencil_wrap, EXT_stencil_two_side, ATI_separate_stencil), and the errors and
// state queries of the stencil commands (limit_queries.cpp).
#include <fmt/format.h>

#include "analysis/compare.hpp"
#include "cases/common/rules.hpp"
#include "cases/stencil/citations.hpp"
#include "cases/stencil/limit_queries.hpp"
#include "cases/stencil/requirements.hpp"
#include "cases/stencil/state_queries.hpp"
#include "harness/registry.hpp"
#include "reference/spec_minimums.hpp"
#include "reference/stencil_write.hpp"

namespace glassay::cases::stencil {

namespace {

// ES 1.1 has no FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE (OES_framebuffer_object's attachment
// queries are type and name only): STENCIL_BITS and DEPTH_BITS give the bound framebuffer's
// depths (es_full_spec_1.1 table 6.23).
Verdict fboStencilBitsEs(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    const GLint stencil = integer(gl, GL_STENCIL_BITS), depth = integer(gl, GL_DEPTH_BITS);
    rules.expectInt("GetIntegerv(STENCIL_BITS) with the FBO bound", stencil,
                    reference::kHarnessStencilBits, "es_full_spec_1.1 table 6.23");
    rules.expectInt("GetIntegerv(DEPTH_BITS) with the FBO bound", depth,
                    reference::kHarnessDepthBits, "es_full_spec_1.1 table 6.23");
    Verdict v = rules.verdict("the harness FBO has 8 stencil and 24 depth bits");
    v.metrics["stencil_bits"] = stencil;
    v.metrics["depth_bits"] = depth;
    return v;
}

Verdict fboStencilBits(CaseContext& ctx) {
    if (ctx.es()) return fboStencilBitsEs(ctx);
    const auto& gl = ctx.gl;
    Rules rules(gl);
    GLint stencil = -1, depth = -1;
    GLASSAY_EXPECT_NO_ERROR(
        rules,
        gl.GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT,
                                               GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencil),
        "GL 3.0 6.1.3");
    GLASSAY_EXPECT_NO_ERROR(
        rules,
        gl.GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                               GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depth),
        "GL 3.0 6.1.3");
    rules.expectInt("FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE of the DEPTH24_STENCIL8 attachment",
                    stencil, reference::kHarnessStencilBits, "GL 3.0 table 3.17");
    rules.expectInt("FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE of the DEPTH24_STENCIL8 attachment", depth,
                    reference::kHarnessDepthBits, "GL 3.0 table 3.17");
    if (ctx.glInfo.compatibilityProfile) {
        rules.expectInt("GetIntegerv(STENCIL_BITS) with the FBO bound",
                        integer(gl, GL_STENCIL_BITS), reference::kHarnessStencilBits,
                        "glspec21 table 6.37");
    }
    Verdict v = rules.verdict("the harness FBO has 8 stencil and 24 depth bits");
    v.metrics["stencil_bits"] = stencil;
    v.metrics["depth_bits"] = depth;
    return v;
}

// Scissored, masked clears leave exactly the values 4.2.2 and 4.2.3 define, and
// ReadPixels(STENCIL_INDEX) returns them: every stencil case reads its counts this way.
Verdict clearReadback(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const core::Rect left{0, 0, w / 2, h}, band{w / 4, h / 4, w / 2, h / 3};

    core::Image8 expected(w, h, 1, 0);
    {
        auto t = ctx.phase(Phase::Render);
        gl.Enable(GL_SCISSOR_TEST);
        gl.Scissor(left.x, left.y, left.width, left.height);
        gl.StencilMask(0xFF);
        gl.ClearStencil(0xA5);
        gl.Clear(GL_STENCIL_BUFFER_BIT);
        gl.Scissor(band.x, band.y, band.width, band.height);
        gl.StencilMask(0x0F);
        gl.ClearStencil(0x3C);
        gl.Clear(GL_STENCIL_BUFFER_BIT);
        gl.Disable(GL_SCISSOR_TEST);
        gl.StencilMask(0xFF);
    }
    const core::Image8 actual = ctx.readStencil();
    {
        auto t = ctx.phase(Phase::Reference);
        reference::clearStencil(expected, left, 0xA5, 0xFF);
        reference::clearStencil(expected, band, 0x3C, 0x0F);
    }
    analysis::ExactDiff diff;
    {
        auto t = ctx.phase(Phase::Analysis);
        diff = analysis::compareExact(actual, expected);
    }
    ctx.savePng("actual", actual);
    ctx.savePng("expected", expected);
    ctx.savePng("error", diff.errorMap);
    ctx.saveExr("difference", analysis::difference(actual, expected));

    Verdict v = diff.mismatches == 0
                    ? Verdict::pass(fmt::format("stencil after two scissored, masked clears "
                                                "matches at all {} pixels",
                                                diff.compared))
                    : Verdict::fail(fmt::format(
                          "stencil after scissored, masked clears differs at {}; glspec21 4.2.2 "
                          "(StencilMask), 4.2.3 (Clear honours scissor and mask), 4.3.2 "
                          "(ReadPixels STENCIL_INDEX)",
                          analysis::describe(diff)));
    v.metrics["mismatched_pixels"] = static_cast<double>(diff.mismatches);
    return v;
}

void acceptsWrapOps(const gl::Api& gl, Rules& rules) {
    const std::string kSource = citedOn(gl.client, "EXT_stencil_wrap; glspec21 4.1.5");
    GLASSAY_EXPECT_NO_ERROR(rules, gl.StencilOp(GL_INCR_WRAP, GL_DECR_WRAP, GL_INCR_WRAP), kSource);
    expectOps(rules, gl, "", GL_INCR_WRAP, GL_DECR_WRAP, GL_INCR_WRAP, kSource);
}

// With two-sided stencil, ActiveStencilFaceEXT picks which face's state the ordinary stencil
// commands and queries address.
void twoSideState(const gl::Api& gl, Rules& rules) {
    constexpr const char* kSource = "EXT_stencil_two_side 4.1.5 and New State";
    rules.expectTrue(gl.IsEnabled(GL_STENCIL_TEST_TWO_SIDE_EXT) == GL_FALSE,
                     "STENCIL_TEST_TWO_SIDE_EXT is enabled in a new context", kSource);
    rules.expectEnum("GetIntegerv(ACTIVE_STENCIL_FACE_EXT) initially",
                     integer(gl, GL_ACTIVE_STENCIL_FACE_EXT), GL_FRONT, kSource);
    gl.Enable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    GLASSAY_EXPECT_NO_ERROR(rules, gl.ActiveStencilFaceEXT(GL_BACK), kSource);
    GLASSAY_EXPECT_NO_ERROR(rules, gl.StencilFunc(GL_LESS, 3, 0x7F), kSource);
    GLASSAY_EXPECT_NO_ERROR(rules, gl.StencilOp(GL_INVERT, GL_INCR, GL_DECR), kSource);
    constexpr ExpectedState kBack[] = {{"STENCIL_FUNC", GL_STENCIL_FUNC, GL_LESS},
                                       {"STENCIL_FAIL", GL_STENCIL_FAIL, GL_INVERT}};
    expectState(rules, gl, kBack, "with the back face active", kSource);
    gl.ActiveStencilFaceEXT(GL_FRONT);
    constexpr ExpectedState kFront[] = {{"STENCIL_FUNC", GL_STENCIL_FUNC, GL_ALWAYS},
                                        {"STENCIL_FAIL", GL_STENCIL_FAIL, GL_KEEP}};
    expectState(rules, gl, kFront, "of the front face after setting the back", kSource);
}

// After the back face's ops were set to (INCR_WRAP, DECR_WRAP, INVERT) and its function to
// (GEQUAL, 5, 0x3F), the back state reads back so and the front face's is untouched.
void expectBackStateApart(Rules& rules, const gl::Api& gl, const char* source) {
    constexpr ExpectedState kBack[] = {
        {"STENCIL_BACK_FAIL", GL_STENCIL_BACK_FAIL, GL_INCR_WRAP},
        {"STENCIL_BACK_PASS_DEPTH_FAIL", GL_STENCIL_BACK_PASS_DEPTH_FAIL, GL_DECR_WRAP},
        {"STENCIL_BACK_PASS_DEPTH_PASS", GL_STENCIL_BACK_PASS_DEPTH_PASS, GL_INVERT},
        {"STENCIL_BACK_FUNC", GL_STENCIL_BACK_FUNC, GL_GEQUAL}};
    expectState(rules, gl, kBack, "", source);
    rules.expectEnum("GetIntegerv(STENCIL_FAIL) of the untouched front face",
                     integer(gl, GL_STENCIL_FAIL), GL_KEEP, source);
    rules.expectEnum("GetIntegerv(STENCIL_FUNC) of the front face", integer(gl, GL_STENCIL_FUNC),
                     GL_ALWAYS, source);
}

void separateStateGl20(const gl::Api& gl, Rules& rules) {
    constexpr const char* kSource = "glspec21 4.1.5, table 6.20";
    GLASSAY_EXPECT_NO_ERROR(
        rules, gl.StencilOpSeparate(GL_BACK, GL_INCR_WRAP, GL_DECR_WRAP, GL_INVERT), kSource);
    GLASSAY_EXPECT_NO_ERROR(rules, gl.StencilFuncSeparate(GL_BACK, GL_GEQUAL, 5, 0x3F), kSource);
    expectBackStateApart(rules, gl, kSource);
}

// ATI_separate_stencil sets the back function with StencilFuncSeparateATI(front, back, ...).
void separateStateAti(const gl::Api& gl, Rules& rules) {
    constexpr const char* kSource = "ATI_separate_stencil, New State";
    GLASSAY_EXPECT_NO_ERROR(
        rules, gl.StencilOpSeparateATI(GL_BACK, GL_INCR_WRAP, GL_DECR_WRAP, GL_INVERT), kSource);
    GLASSAY_EXPECT_NO_ERROR(rules, gl.StencilFuncSeparateATI(GL_ALWAYS, GL_GEQUAL, 5, 0x3F),
                            kSource);
    expectBackStateApart(rules, gl, kSource);
}

// One case of stencil.limits.*: a check of its own (`check`), or rules (`rules`) that pass with
// `passMessage` when none breaks.
struct LimitCase {
    const char* name;
    const char* text;
    Requirements (*needs)();
    Verdict (*check)(CaseContext&) = nullptr;
    void (*rules)(const gl::Api&, Rules&) = nullptr;
    const char* passMessage = nullptr;
    // On OpenGL ES 1.1 (nullptr: desktop only): the separate and two-sided rows have no ES
    // counterpart (es_full_spec_1.1 4.1.5 is one-sided), and clear_readback reads with
    // ReadPixels(STENCIL_INDEX), which ES lacks (4.3.1): stencil.readback covers it there.
    EsNeeds esNeeds = nullptr;

    std::string id() const { return std::string("stencil.limits.") + name; }
    std::string description() const { return text; }
    Requirements requirements() const { return needs(); }
    std::vector<ClientApi> apis() const { return apisOf(esNeeds != nullptr); }
    Requirements requirements(ClientApi api) const { return needsOn(api, needs, esNeeds); }
};

Verdict runLimitCase(CaseContext& ctx, const LimitCase& c) {
    if (c.check) return c.check(ctx);
    Rules rules(ctx.gl);
    c.rules(ctx.gl, rules);
    if (!ctx.es() || c.rules != stateQueries) return rules.verdict(c.passMessage);
    // ES 1.1 allows either answer for the reference query (limit_queries.cpp): the last call
    // passed -5, so the query now says which the implementation chose.
    const GLint ref = integer(ctx.gl, GL_STENCIL_REF);
    Verdict v = rules.verdict(
        "stencil state queries return the initial values, what was set, and an allowed reference");
    v.info["choice.stencil_ref_query"] = ref == 0    ? "clamped to [0, 255]"
                                         : ref == -5 ? "the value passed"
                                                     : "neither";
    return v;
}

// The state and buffers, reported first.
constexpr LimitCase kStateAndBuffers[] = {
    {"fbo_stencil_bits",
     "The harness FBO's DEPTH24_STENCIL8 attachment has 8 stencil and 24 depth bits",
     framebufferQueries, fboStencilBits, nullptr, nullptr, none},
    {"clear_readback",
     "Scissored, masked stencil clears read back exactly through ReadPixels(STENCIL_INDEX)", none,
     clearReadback},
    {"wrap_ops", "StencilOp accepts INCR_WRAP and DECR_WRAP", wrapOps, nullptr, acceptsWrapOps,
     "StencilOp accepts INCR_WRAP and DECR_WRAP and reads them back", esWrapOps},
    {"two_side_state",
     "EXT_stencil_two_side keeps separate front and back state under ActiveStencilFaceEXT",
     twoSideExt, nullptr, twoSideState,
     "front and back stencil state are separate under ActiveStencilFaceEXT"},
    {"separate_state_gl20",
     "StencilOpSeparate and StencilFuncSeparate set the back face apart from the front",
     separateStencil, nullptr, separateStateGl20,
     "back-face stencil ops and function are set apart from the front face"},
    {"separate_state_ati",
     "StencilOpSeparateATI and StencilFuncSeparateATI set the back face apart from the front",
     atiSeparate, nullptr, separateStateAti,
     "back-face stencil ops and function are set apart from the front face"},
};

// The errors and state queries (limit_queries.cpp), reported after the other stencil groups.
constexpr LimitCase kErrorsAndQueries[] = {
    {"invalid_enums",
     "StencilFunc and StencilOp give INVALID_ENUM for bad enums and keep their state", none,
     nullptr, invalidEnums, "StencilFunc and StencilOp reject bad enums and keep their state",
     none},
    {"invalid_enums_gl20",
     "StencilOpSeparate, StencilFuncSeparate and StencilMaskSeparate reject bad enums",
     separateStencil, nullptr, invalidEnumsGl20,
     "StencilOpSeparate, StencilFuncSeparate and StencilMaskSeparate reject bad faces and enums "
     "and keep their state"},
    {"invalid_enums_ext",
     "ActiveStencilFaceEXT gives INVALID_ENUM for faces other than FRONT and BACK", twoSideExt,
     nullptr, invalidEnumsExt, "ActiveStencilFaceEXT rejects faces other than FRONT and BACK"},
    {"invalid_enums_ati",
     "StencilOpSeparateATI and StencilFuncSeparateATI give INVALID_ENUM for bad enums", atiSeparate,
     nullptr, invalidEnumsAti, "StencilOpSeparateATI and StencilFuncSeparateATI reject bad enums"},
    {"state_queries", "Stencil state queries: initial values, what was set, ref clamped", none,
     nullptr, stateQueries,
     "stencil state queries return the initial values, what was set, and the clamped reference",
     none},
    {"back_state_queries", "Back-face ref, value mask and write mask queries (GL 2.0)",
     separateStencil, nullptr, backStateQueries,
     "back stencil ref, value mask and write mask queries return what was set, apart from the "
     "front"},
    {"two_side_mask_queries",
     "EXT_stencil_two_side: ref, value mask and write mask queries follow the active face",
     twoSideExt, nullptr, twoSideMaskQueries,
     "EXT_stencil_two_side ref, value mask and write mask queries follow the active face"},
};

}  // namespace

void addLimits(Registry& r) {
    addRows(r, kStateAndBuffers, runLimitCase);
}

void addLimitQueries(Registry& r) {
    addRows(r, kErrorsAndQueries, runLimitCase);
}

}  // namespace glassay::cases::stencil
