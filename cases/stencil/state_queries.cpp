#include "cases/stencil/state_queries.hpp"

#include <fmt/format.h>

namespace glassay::cases::stencil {

GLint integer(const gl::Api& gl, GLenum pname) {
    GLint v = -1;
    gl.GetIntegerv(pname, &v);
    return v;
}

void expectState(Rules& rules, const gl::Api& gl, std::span<const ExpectedState> queries,
                 std::string_view when, std::string_view source) {
    for (const ExpectedState& q : queries) {
        const std::string name =
            fmt::format("GetIntegerv({}){}{}", q.name, when.empty() ? "" : " ", when);
        if (q.isEnum)
            rules.expectEnum(name, integer(gl, q.pname), static_cast<GLenum>(q.value), source);
        else
            rules.expectInt(name, integer(gl, q.pname), q.value, source);
    }
}

void expectOps(Rules& rules, const gl::Api& gl, std::string_view when, GLenum sfail, GLenum dpfail,
               GLenum dppass, std::string_view source) {
    const ExpectedState queries[] = {
        {"STENCIL_FAIL", GL_STENCIL_FAIL, static_cast<GLint>(sfail)},
        {"STENCIL_PASS_DEPTH_FAIL", GL_STENCIL_PASS_DEPTH_FAIL, static_cast<GLint>(dpfail)},
        {"STENCIL_PASS_DEPTH_PASS", GL_STENCIL_PASS_DEPTH_PASS, static_cast<GLint>(dppass)}};
    expectState(rules, gl, queries, when, source);
}

}  // namespace glassay::cases::stencil
