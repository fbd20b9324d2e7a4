#include "cases/stencil/state_queries.hpp"

#include <fmt/format.h>

namespace glassay::cases::stencil {

GLint integer(const gl::Api& gl, GLenum pname) {
    GLint v = -1;
    gl.GetIntegerv(pname, &v);
    return v;
}

void expectOps(Rules& rules, const gl::Api& gl, std::string_view when, GLenum sfail, GLenum dpfail,
               GLenum dppass, std::string_view source) {
    struct Query {
        const char* name;
        GLenum pname, expected;
    };
    const Query queries[] = {{"STENCIL_FAIL", GL_STENCIL_FAIL, sfail},
                             {"STENCIL_PASS_DEPTH_FAIL", GL_STENCIL_PASS_DEPTH_FAIL, dpfail},
                             {"STENCIL_PASS_DEPTH_PASS", GL_STENCIL_PASS_DEPTH_PASS, dppass}};
    for (const Query& q : queries)
        rules.expectEnum(fmt::format("GetIntegerv({}){}{}", q.name, when.empty() ? "" : " ", when),
                         integer(gl, q.pname), q.expected, source);
}

}  // namespace glassay::cases::stencil
