#pragma once
// Stencil state read back through GetIntegerv, shared by the stencil.limits cases.
#include <span>
#include <string_view>

#include "cases/common/rules.hpp"

namespace glassay::cases::stencil {

// -1 if the query writes nothing.
GLint integer(const gl::Api& gl, GLenum pname);

// One GetIntegerv query and the value the spec demands of it: an enum (named in a message as
// one) or an integer.
struct ExpectedState {
    const char* name;  // the pname as a message names it: "STENCIL_BACK_FUNC"
    GLenum pname;
    GLint value;
    bool isEnum = true;
};
constexpr ExpectedState expectedInt(const char* name, GLenum pname, GLint value) {
    return {name, pname, value, false};
}

// Each query against its value; `when` ("initially", "after ...", or empty) ends each query's
// name in a message: "GetIntegerv(STENCIL_FUNC) after the rejected calls".
void expectState(Rules& rules, const gl::Api& gl, std::span<const ExpectedState> queries,
                 std::string_view when, std::string_view source);

// STENCIL_FAIL, STENCIL_PASS_DEPTH_FAIL and STENCIL_PASS_DEPTH_PASS (glspec21 table 6.20) against
// the ops expected.
void expectOps(Rules& rules, const gl::Api& gl, std::string_view when, GLenum sfail, GLenum dpfail,
               GLenum dppass, std::string_view source);

}  // namespace glassay::cases::stencil
