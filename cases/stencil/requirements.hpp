#pragma once
// What the stencil cases need from the GL, written once for the whole family. The order of the
// alternatives and of the extensions within each is what a skip message names, so it is part of
// the report: a function here is changed only together with the reports that quote it.
#include <vector>

#include "harness/gl/client_api.hpp"
#include "harness/registry.hpp"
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

// OpenGL ES 3 and the core profile have two-sided stencil (StencilOpSeparate, StencilFuncSeparate,
// StencilMaskSeparate) and the wrapping ops as core (es_spec_3.2 15.1.2, glspec46.core 17.3.3),
// and no EXT_stencil_two_side or ATI_separate_stencil. DEPTH_CLAMP is core from GL 3.2 (every
// core context glassay makes is 3.3 or later); ES 3 has it only with EXT_depth_clamp. A row names
// what it needs there, or nothing (ShaderNeeds nullptr) when it rests on fixed function or on
// the desktop extensions.
using ShaderNeeds = Requirements (*)(ClientApi);

inline Requirements shaderCore(ClientApi) {
    return {};
}

inline Requirements shaderDepthClamp(ClientApi api) {
    if (api == ClientApi::Gles3) return extension("GL_EXT_depth_clamp");
    return {};
}

// The APIs of a row: desktop GL, ES 1.1 where `onEs`, ES 3 and the core profile where `onShaders`.
using glassay::apisOf;
inline std::vector<ClientApi> apisOf(bool onEs, bool onShaders) {
    std::vector<ClientApi> apis = glassay::apisOf(onEs);
    if (onShaders)
        for (ClientApi a : shaderApis()) apis.push_back(a);
    return apis;
}

// What a row needs on `api`, the shader APIs included.
inline Requirements needsOn(ClientApi api, Requirements (*desktop)(), EsNeeds es,
                            ShaderNeeds shaders) {
    if (shaderOnly(api)) return shaders(api);
    return needsOn(api, desktop, es);
}

}  // namespace glassay::cases::stencil
