// The stencil state and buffers shadow volumes depend on (glspec21 4.1.5, 4.2.2, 4.2.3, 4.3.2;
// EXT_stencil_wrap, EXT_stencil_two_side, ATI_separate_stencil).
#include <fmt/format.h>

#include "analysis/compare.hpp"
#include "cases/all_cases.hpp"
#include "cases/common/rules.hpp"
#include "cases/stencil/state_queries.hpp"
#include "harness/gl/enum_names.hpp"
#include "reference/spec_minimums.hpp"
#include "reference/stencil_write.hpp"

namespace glassay::cases {

namespace {

const std::vector<Requirement> kFramebufferQueries = {{{3, 0}, {}},
                                                      {{1, 0}, {"GL_ARB_framebuffer_object"}}};

using stencil::integer;

Verdict fboStencilBits(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    GLint stencil = -1, depth = -1;
    gl.GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT,
                                           GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencil);
    gl.GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                           GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depth);
    rules.expectNoError("GetFramebufferAttachmentParameteriv(STENCIL_SIZE, DEPTH_SIZE)",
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

Verdict wrapOps(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    constexpr const char* kSource = "EXT_stencil_wrap; glspec21 4.1.5";
    gl.StencilOp(GL_INCR_WRAP, GL_DECR_WRAP, GL_INCR_WRAP);
    rules.expectNoError("StencilOp(INCR_WRAP, DECR_WRAP, INCR_WRAP)", kSource);
    stencil::expectOps(rules, gl, "", GL_INCR_WRAP, GL_DECR_WRAP, GL_INCR_WRAP, kSource);
    return rules.verdict("StencilOp accepts INCR_WRAP and DECR_WRAP and reads them back");
}

// With two-sided stencil, ActiveStencilFaceEXT picks which face's state the ordinary stencil
// commands and queries address.
Verdict twoSideState(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    constexpr const char* kSource = "EXT_stencil_two_side 4.1.5 and New State";
    rules.expectTrue(gl.IsEnabled(GL_STENCIL_TEST_TWO_SIDE_EXT) == GL_FALSE,
                     "STENCIL_TEST_TWO_SIDE_EXT is enabled in a new context", kSource);
    rules.expectEnum("GetIntegerv(ACTIVE_STENCIL_FACE_EXT) initially",
                     integer(gl, GL_ACTIVE_STENCIL_FACE_EXT), GL_FRONT, kSource);
    gl.Enable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    gl.ActiveStencilFaceEXT(GL_BACK);
    gl.StencilFunc(GL_LESS, 3, 0x7F);
    gl.StencilOp(GL_INVERT, GL_INCR, GL_DECR);
    rules.expectNoError("ActiveStencilFaceEXT(BACK); StencilFunc; StencilOp", kSource);
    rules.expectEnum("GetIntegerv(STENCIL_FUNC) with the back face active",
                     integer(gl, GL_STENCIL_FUNC), GL_LESS, kSource);
    rules.expectEnum("GetIntegerv(STENCIL_FAIL) with the back face active",
                     integer(gl, GL_STENCIL_FAIL), GL_INVERT, kSource);
    gl.ActiveStencilFaceEXT(GL_FRONT);
    rules.expectEnum("GetIntegerv(STENCIL_FUNC) of the front face after setting the back",
                     integer(gl, GL_STENCIL_FUNC), GL_ALWAYS, kSource);
    rules.expectEnum("GetIntegerv(STENCIL_FAIL) of the front face after setting the back",
                     integer(gl, GL_STENCIL_FAIL), GL_KEEP, kSource);
    return rules.verdict("front and back stencil state are separate under ActiveStencilFaceEXT");
}

// Setting the back face's ops and function leaves the front face's alone. `setBack` sets the
// back face to ops (INCR_WRAP, DECR_WRAP, INVERT) and function (GEQUAL, 5, 0x3F), front ALWAYS.
Verdict separateState(CaseContext& ctx, void (*setBack)(const gl::Api&), const char* call,
                      const char* source) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    setBack(gl);
    rules.expectNoError(call, source);
    rules.expectEnum("GetIntegerv(STENCIL_BACK_FAIL)", integer(gl, GL_STENCIL_BACK_FAIL),
                     GL_INCR_WRAP, source);
    rules.expectEnum("GetIntegerv(STENCIL_BACK_PASS_DEPTH_FAIL)",
                     integer(gl, GL_STENCIL_BACK_PASS_DEPTH_FAIL), GL_DECR_WRAP, source);
    rules.expectEnum("GetIntegerv(STENCIL_BACK_PASS_DEPTH_PASS)",
                     integer(gl, GL_STENCIL_BACK_PASS_DEPTH_PASS), GL_INVERT, source);
    rules.expectEnum("GetIntegerv(STENCIL_BACK_FUNC)", integer(gl, GL_STENCIL_BACK_FUNC), GL_GEQUAL,
                     source);
    rules.expectEnum("GetIntegerv(STENCIL_FAIL) of the untouched front face",
                     integer(gl, GL_STENCIL_FAIL), GL_KEEP, source);
    rules.expectEnum("GetIntegerv(STENCIL_FUNC) of the front face", integer(gl, GL_STENCIL_FUNC),
                     GL_ALWAYS, source);
    return rules.verdict("back-face stencil ops and function are set apart from the front face");
}

void setBackGl20(const gl::Api& gl) {
    gl.StencilOpSeparate(GL_BACK, GL_INCR_WRAP, GL_DECR_WRAP, GL_INVERT);
    gl.StencilFuncSeparate(GL_BACK, GL_GEQUAL, 5, 0x3F);
}

void setBackAti(const gl::Api& gl) {
    gl.StencilOpSeparateATI(GL_BACK, GL_INCR_WRAP, GL_DECR_WRAP, GL_INVERT);
    gl.StencilFuncSeparateATI(GL_ALWAYS, GL_GEQUAL, 5, 0x3F);
}

}  // namespace

void addStencilLimits(Registry& r) {
    r.add({"stencil.limits.fbo_stencil_bits",
           "The harness FBO's DEPTH24_STENCIL8 attachment has 8 stencil and 24 depth bits",
           kFramebufferQueries},
          fboStencilBits);
    r.add({"stencil.limits.clear_readback",
           "Scissored, masked stencil clears read back exactly through ReadPixels(STENCIL_INDEX)",
           {}},
          clearReadback);
    r.add({"stencil.limits.wrap_ops",
           "StencilOp accepts INCR_WRAP and DECR_WRAP",
           {{{1, 4}, {}}, {{1, 0}, {"GL_EXT_stencil_wrap"}}}},
          wrapOps);
    r.add({"stencil.limits.two_side_state",
           "EXT_stencil_two_side keeps separate front and back state under ActiveStencilFaceEXT",
           {{{1, 0}, {"GL_EXT_stencil_two_side"}}}},
          twoSideState);
    r.add({"stencil.limits.separate_state_gl20",
           "StencilOpSeparate and StencilFuncSeparate set the back face apart from the front",
           {{{2, 0}, {}}}},
          [](CaseContext& ctx) {
              return separateState(ctx, setBackGl20,
                                   "StencilOpSeparate(BACK, ...); StencilFuncSeparate(BACK, ...)",
                                   "glspec21 4.1.5, table 6.20");
          });
    r.add({"stencil.limits.separate_state_ati",
           "StencilOpSeparateATI and StencilFuncSeparateATI set the back face apart from the front",
           {{{1, 0}, {"GL_ATI_separate_stencil"}}}},
          [](CaseContext& ctx) {
              return separateState(ctx, setBackAti,
                                   "StencilOpSeparateATI(BACK, ...); StencilFuncSeparateATI(...)",
                                   "ATI_separate_stencil, New State");
          });
}

}  // namespace glassay::cases
