#pragma once
// Stencil state read back through GetIntegerv, shared by the limits and query cases.
#include <string_view>

#include "cases/common/rules.hpp"

namespace glassay::cases::stencil {

// -1 if the query writes nothing.
GLint integer(const gl::Api& gl, GLenum pname);

// STENCIL_FAIL, STENCIL_PASS_DEPTH_FAIL and STENCIL_PASS_DEPTH_PASS (glspec21 table 6.20) against
// the ops expected; `when` ("initially", "after ...", or empty) ends each query's name.
void expectOps(Rules& rules, const gl::Api& gl, std::string_view when, GLenum sfail, GLenum dpfail,
               GLenum dppass, std::string_view source);

}  // namespace glassay::cases::stencil
