#include <gtest/gtest.h>

#include "cases/common/rules.hpp"

namespace glassay::cases {
namespace {

// A GL whose only entry point reports the error a test sets, once, as glGetError does.
GLenum gPendingError = GL_NO_ERROR;
GLenum GLAPIENTRY fakeGetError() {
    return std::exchange(gPendingError, GL_NO_ERROR);
}
void GLAPIENTRY fakeStencilFunc(GLenum, GLint, GLuint) {}

gl::Api fakeGl() {
    gl::Api api;
    api.GetError = fakeGetError;
    api.StencilFunc = fakeStencilFunc;
    return api;
}

TEST(Rules, AFailedErrorCheckQuotesTheCallAsWrittenWithItsTokensUnexpanded) {
    const gl::Api gl = fakeGl();
    Rules rules(gl);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM, gl.StencilFunc(GL_INVERT, 0, 0xFF),
                         "glspec21 4.1.5");
    const Verdict v = rules.verdict("unused");
    EXPECT_EQ(v.status, Status::Fail);
    EXPECT_EQ(v.message,
              "StencilFunc(GL_INVERT, 0, 0xFF) generated GL_NO_ERROR where the spec demands "
              "GL_INVALID_ENUM; glspec21 4.1.5");
}

TEST(Rules, TheLoopVariantNamesTheValuesAndTheNoErrorVariantPassesQuietly) {
    const gl::Api gl = fakeGl();
    Rules rules(gl);
    gPendingError = GL_INVALID_VALUE;
    GLASSAY_EXPECT_NO_ERROR(rules, gl.StencilFunc(GL_ALWAYS, 0, 0xFF), "s");
    const GLenum func = GL_NEVER;
    GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_VALUE, gl.StencilFunc(func, -1, 0), "func = NEVER",
                            "s");
    const Verdict v = rules.verdict("unused");
    EXPECT_EQ(v.message,
              "2 rules broken:\n"
              "StencilFunc(GL_ALWAYS, 0, 0xFF) generated GL_INVALID_VALUE where the spec demands "
              "GL_NO_ERROR; s\n"
              "StencilFunc(func, -1, 0) with func = NEVER generated GL_NO_ERROR where the spec "
              "demands GL_INVALID_VALUE; s");
    Rules quiet(gl);
    GLASSAY_EXPECT_NO_ERROR(quiet, gl.StencilFunc(GL_ALWAYS, 0, 0xFF), "s");
    EXPECT_EQ(quiet.verdict("held").message, "held");
}

}  // namespace
}  // namespace glassay::cases
