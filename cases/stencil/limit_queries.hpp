#pragma once
// The error and state-query checks of stencil.limits.* (registered from limits.cpp, which gives
// each its case id, description and pass message). Each adds its broken rules to `rules`.
#include "cases/common/rules.hpp"

namespace glassay::cases::stencil {

// StencilFunc and StencilOp: INVALID_ENUM for bad enums, state kept.
void invalidEnums(const gl::Api& gl, Rules& rules);
// The same for StencilOpSeparate, StencilFuncSeparate and StencilMaskSeparate (GL 2.0).
void invalidEnumsGl20(const gl::Api& gl, Rules& rules);
// ActiveStencilFaceEXT takes only FRONT and BACK.
void invalidEnumsExt(const gl::Api& gl, Rules& rules);
// StencilOpSeparateATI and StencilFuncSeparateATI.
void invalidEnumsAti(const gl::Api& gl, Rules& rules);

// Initial stencil state, what was set, ref clamped.
void stateQueries(const gl::Api& gl, Rules& rules);
// The back face's ref and masks (GL 2.0).
void backStateQueries(const gl::Api& gl, Rules& rules);
// Under EXT_stencil_two_side, the queries follow the active face.
void twoSideMaskQueries(const gl::Api& gl, Rules& rules);

}  // namespace glassay::cases::stencil
