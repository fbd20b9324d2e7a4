#include <stdexcept>

#include <fmt/format.h>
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

// Two named rules after a check of the case as a whole: each rule lists only its own lines, the
// case's message every line as before.
TEST(Rules, NamedRulesEachListTheirOwnBrokenLinesAndTheCaseListsThemAll) {
    const gl::Api gl = fakeGl();
    Rules rules(gl);
    rules.expectInt("whole", 1, 2, "s");
    rules.rule("getfv_clamped", "GetTexEnvfv returns the clamped colour");
    rules.expectFloat("fv[0]", 1.5f, 1.0f, "s");
    rules.expectFloat("fv[1]", -0.5f, 0.0f, "s");
    rules.rule("no_error", "no call raises an error");
    GLASSAY_EXPECT_NO_ERROR(rules, gl.StencilFunc(GL_ALWAYS, 0, 0xFF), "s");
    rules.rule("getxv_clamped", "GetTexEnvxv returns the clamped colour");
    rules.expectInt("xv[0]", 98304, 65536, "s");
    const Verdict v = rules.verdict("unused");
    EXPECT_EQ(v.status, Status::Fail);
    EXPECT_EQ(v.message,
              "4 rules broken:\n"
              "whole returned 1 where the spec demands 2; s\n"
              "fv[0] returned 1.5 where the spec demands 1; s\n"
              "fv[1] returned -0.5 where the spec demands 0; s\n"
              "xv[0] returned 98304 where the spec demands 65536; s");
    ASSERT_EQ(v.rules.size(), 3u);
    EXPECT_EQ(v.rules[0].name, "getfv_clamped");
    EXPECT_EQ(v.rules[0].status, Status::Fail);
    EXPECT_EQ(v.rules[0].message,
              "2 checks broken:\n"
              "fv[0] returned 1.5 where the spec demands 1; s\n"
              "fv[1] returned -0.5 where the spec demands 0; s");
    EXPECT_EQ(v.rules[1].name, "no_error");
    EXPECT_EQ(v.rules[1].status, Status::Pass);
    EXPECT_EQ(v.rules[1].message, "no call raises an error");
    EXPECT_EQ(v.rules[2].name, "getxv_clamped");
    EXPECT_EQ(v.rules[2].status, Status::Fail);
    EXPECT_EQ(v.rules[2].message, "xv[0] returned 98304 where the spec demands 65536; s");
}

// A loop whose steps check two rules goes back to each by name: the lines keep their order in
// the case's message and land in their own rule.
TEST(Rules, GoingBackToARuleByNameAddsToItAndKeepsItsPlaceAndDemand) {
    const gl::Api gl = fakeGl();
    Rules rules(gl);
    for (int i = 0; i < 2; ++i) {
        rules.rule("accepts", "the call is accepted");
        rules.expectInt(fmt::format("a{}", i), 0, 1, "s");
        rules.rule("reads_back", i == 0 ? "the value reads back" : "");
        rules.expectInt(fmt::format("r{}", i), 0, i == 0 ? 0 : 1, "s");
    }
    const Verdict v = rules.verdict("unused");
    EXPECT_EQ(v.message,
              "3 rules broken:\n"
              "a0 returned 0 where the spec demands 1; s\n"
              "a1 returned 0 where the spec demands 1; s\n"
              "r1 returned 0 where the spec demands 1; s");
    ASSERT_EQ(v.rules.size(), 2u);
    EXPECT_EQ(v.rules[0].name, "accepts");
    EXPECT_EQ(v.rules[0].message.substr(0, 16), "2 checks broken:");
    EXPECT_EQ(v.rules[1].name, "reads_back");
    EXPECT_EQ(v.rules[1].status, Status::Fail);
    EXPECT_EQ(v.rules[1].message, "r1 returned 0 where the spec demands 1; s");
}

TEST(Rules, AllRulesHoldingPassTheCaseWithItsMessageAndEveryRule) {
    const gl::Api gl = fakeGl();
    Rules rules(gl);
    rules.rule("first", "one");
    rules.expectTrue(true, "unused", "s");
    rules.rule("second");
    const Verdict v = rules.verdict("held");
    EXPECT_EQ(v.status, Status::Pass);
    EXPECT_EQ(v.message, "held");
    ASSERT_EQ(v.rules.size(), 2u);
    EXPECT_EQ(v.rules[0].status, Status::Pass);
    EXPECT_EQ(v.rules[0].message, "one");
    EXPECT_EQ(v.rules[1].message, "holds");
    Rules plain(gl);
    EXPECT_TRUE(plain.verdict("held").rules.empty());
}

TEST(Rules, ANameThatCannotBeARowIsGlassaysBug) {
    const gl::Api gl = fakeGl();
    Rules rules(gl);
    EXPECT_THROW(rules.rule("Get-fv", "x"), std::logic_error);
    EXPECT_THROW(rules.rule("", "x"), std::logic_error);
}

}  // namespace
}  // namespace glassay::cases
