#pragma once
// What the stencil cases need from the GL, written once for the whole family. The order of the
// alternatives and of the extensions within each is what a skip message names, so it is part of
// the report: a function here is changed only together with the reports that quote it.
#include <vector>

#include "harness/gl/client_api.hpp"
#include "harness/requirements.hpp"

namespace glassay::cases::stencil {

inline Requirements none() {
    return {};
}

// INCR_WRAP and DECR_WRAP: core from GL 1.4, EXT_stencil_wrap before.
inline Requirements wrapOps() {
    return anyOf(glVersion(1, 4), extension("GL_EXT_stencil_wrap"));
}

// StencilOpSeparate, StencilFuncSeparate, StencilMaskSeparate and the back-face queries.
inline Requirements separateStencil() {
    return glVersion(2, 0);
}

inline Requirements twoSideExt() {
    return extension("GL_EXT_stencil_two_side");
}

inline Requirements atiSeparate() {
    return extension("GL_ATI_separate_stencil");
}

// DEPTH_CLAMP: core from GL 3.2, ARB_depth_clamp before.
inline Requirements depthClamp() {
    return anyOf(glVersion(3, 2), extension("GL_ARB_depth_clamp"));
}

// GetFramebufferAttachmentParameteriv on the harness FBO.
inline Requirements framebufferQueries() {
    return anyOf(glVersion(3, 0), extension("GL_ARB_framebuffer_object"));
}

// One-pass z-pass through one of the two-sided extensions: with the wrapping ops, the extension
// named before the core version.
inline Requirements zPassTwoSidedExt() {
    return allOf(twoSideExt(), anyOf(extension("GL_EXT_stencil_wrap"), glVersion(1, 4)));
}
inline Requirements zPassTwoSidedAti() {
    return allOf(atiSeparate(), anyOf(extension("GL_EXT_stencil_wrap"), glVersion(1, 4)));
}

// One-pass z-fail: two-sided stencil with the wrapping ops of GL 1.4 and DEPTH_CLAMP.
inline Requirements zFailTwoSidedGl20() {
    return allOf(separateStencil(), depthClamp());
}
inline Requirements zFailTwoSidedExt() {
    return allOf(twoSideExt(), glVersion(1, 4), depthClamp());
}
inline Requirements zFailTwoSidedAti() {
    return allOf(atiSeparate(), glVersion(1, 4), depthClamp());
}

// Lattice cases of two-sided stencil, whose draws use every op, the wrapping ones included.
inline Requirements twoSideExtWithWrap() {
    return allOf(twoSideExt(), wrapOps());
}
inline Requirements atiSeparateWithWrap() {
    return allOf(atiSeparate(), wrapOps());
}

// OpenGL ES 1.1 has one-sided stencil only (es_full_spec_1.1 4.1.5: StencilFunc, StencilOp,
// StencilMask; no separate or two-sided state, no DEPTH_CLAMP); the wrapping ops come from
// OES_stencil_wrap (extension pack, chapter 6). A row names what it needs there, or nothing
// (EsNeeds nullptr) when ES cannot express it.
using EsNeeds = Requirements (*)();

inline Requirements esWrapOps() {
    return extension("GL_OES_stencil_wrap");
}

// What a row needs on `api`: `desktop` on desktop GL, `es` on ES 1.1.
inline Requirements needsOn(ClientApi api, Requirements (*desktop)(), EsNeeds es) {
    return api == ClientApi::Gl ? desktop() : es();
}

}  // namespace glassay::cases::stencil
